# filled by the simulator
