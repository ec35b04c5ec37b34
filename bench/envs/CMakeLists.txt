# Benchmarks of the envs plugins.
