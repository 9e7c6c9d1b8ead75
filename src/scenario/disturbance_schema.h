// Schema sections of `disturbances[]` and `detection` (scenario/schema.cc lists them).
#pragma once

#include "scenario/schema.h"

namespace armbench {

SchemaSection DisturbancesSchema();
SchemaSection DetectionSchema();

}  // namespace armbench
