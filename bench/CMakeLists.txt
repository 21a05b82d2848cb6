# google-benchmark micro benchmarks (filled in by the benchmark issues).
