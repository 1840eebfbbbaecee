// Planted: OpenCV in a public core header.
#include <opencv2/core.hpp>
