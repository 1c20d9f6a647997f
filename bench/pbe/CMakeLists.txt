# pbe benchmarks
