// A run's checkpoint: checkpoint.bin in the run folder, holding the trainer's counters and
// random streams, the agent (networks, optimiser, counters) and the replay buffer.
//
// It is written atomically (write_atomically: a temporary file, flushed to disk, renamed
// over the previous one), so the last good checkpoint stays until the new one is complete,
// and a run killed at any moment resumes from a whole checkpoint. A truncated or corrupted file is a clear error.
#pragma once

#include <filesystem>
#include <vn/plugin.hpp>

#include "train/trainer.hpp"

namespace vn::host {

void write_checkpoint(const std::filesystem::path& run_folder, const TrainerState& state, const Agent& agent,
                      const ReplayBuffer& buffer);

// False when the folder has no checkpoint; otherwise restores the state, the agent and,
// unless `buffer` is null (evaluation needs none), the buffer, or throws.
bool read_checkpoint(const std::filesystem::path& run_folder, TrainerState& state, Agent& agent,
                     ReplayBuffer* buffer);

}  // namespace vn::host
