// Clean: downward include.
#include "core/params/ParameterSet.h"
