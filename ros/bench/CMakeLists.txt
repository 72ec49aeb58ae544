# Google Benchmark of the node's pipeline (added with the benchmark).
