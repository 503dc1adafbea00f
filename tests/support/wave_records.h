#pragma once
// The wave-gauge record measurements (tests/support/wave_measures.h) with the run-folder helpers
// beside them, for the validation wave tests that run the app's pipeline and read its CSVs.
#include "tests/support/run_support.h"
#include "tests/support/wave_measures.h"
