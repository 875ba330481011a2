// Counts heap allocations, so the pipeline can show that a steady scene allocates
// nothing per frame (house rule 1). Every operator new in the program is counted.
#pragma once
#include <cstdint>

namespace easel {
uint64_t allocation_count();
}
