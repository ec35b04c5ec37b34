#!/bin/bash
# The paper's comparisons (configs/sweeps/paper_results.yaml) over a Slurm cluster: rank 0
# deals the 48 runs, one at a time, to whichever of the other ranks is free, and writes the
# report when the last one ends. Each run takes one core for about 12 minutes and under
# 1 GB, so 16 workers finish the grid in three rounds, about 40 minutes. Submit it from the
# project root of a built checkout (make build) on a shared file system:
#   sbatch docs/slurm/paper_results.sbatch
# A job that ends early loses nothing: submit it again and the sweep skips the finished
# runs and resumes the killed ones from their checkpoints.
#SBATCH --job-name=viznav-paper-results
#SBATCH --ntasks=17
#SBATCH --cpus-per-task=1
#SBATCH --mem-per-cpu=2G
#SBATCH --time=01:30:00
#SBATCH --output=viznav-paper-results-%j.log
set -euo pipefail
cd "${SLURM_SUBMIT_DIR}"
export OMP_NUM_THREADS="${SLURM_CPUS_PER_TASK}"
# Slurm's PMIx starts the ranks as mpirun would; on clusters without it, use
#   mpirun -n "${SLURM_NTASKS}" build/bin/vnhost sweep configs/sweeps/paper_results.yaml
srun --mpi=pmix build/bin/vnhost sweep configs/sweeps/paper_results.yaml
