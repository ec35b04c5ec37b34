# Benchmarks of the agents plugins.
