// Planted: base includes io, a layer above it.
#include "core/io/ImporterRegistry.h"
