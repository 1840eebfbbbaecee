// Planted: a core folder docs/layers.txt does not list.
#include "core/base/Result.h"
