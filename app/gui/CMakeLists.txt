# filled by the GUI shell
