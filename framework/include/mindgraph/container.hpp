#pragma once
// Memory containers live with memory objects (memory.hpp): a container is a memory.
#include "mindgraph/memory.hpp"
