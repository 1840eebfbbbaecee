// Planted: a plugin including widgets.
#include "widgets/view/PointCloudView.h"
