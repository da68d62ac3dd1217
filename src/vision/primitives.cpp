// The primitive types are plain data; this unit keeps the library non-empty
// and checks that the header stands on its own.
#include "vision/primitives.hpp"
