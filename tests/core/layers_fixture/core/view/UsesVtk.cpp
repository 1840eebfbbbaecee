// Planted: VTK in core.
#include <vtkRenderer.h>
