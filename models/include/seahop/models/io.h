#pragma once
// The output helpers moved to seahop/base/io.h (the base module); this header keeps code written against
// seahop 0.1 building.
#include "seahop/base/io.h"
