# benchmarks: one executable per module, added by each module
