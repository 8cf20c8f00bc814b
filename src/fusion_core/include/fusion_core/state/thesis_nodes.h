#pragma once
// Compatibility: the thesis's three nodes moved to the experiments folder with the rest of the
// chapter-3 harness. Include "fusion_core/experiments/thesis_nodes.h" in new code.
#include "fusion_core/experiments/thesis_nodes.h"
