// Clean: downward includes, OpenCV in a .cpp, a file beside this one.
#include "core/geometry/Cloud.h"
#include "Fine.h"
#include <opencv2/core.hpp>
#include <vector>
