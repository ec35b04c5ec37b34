# Benchmarks of the buffers plugins.
