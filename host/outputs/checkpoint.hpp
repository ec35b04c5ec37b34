// A run's checkpoint: checkpoint.bin in the run folder, three sections of the SDK's one
// checkpoint container (vn/checkpoint_io.hpp): "trainer" (the trainer's counters and random
// streams), "agent" (what the agent saves: networks, optimiser, counters) and "buffer"
// (what the replay buffer saves).
//
// It is streamed to a temporary file as it is written, with no copy of the buffer in
// memory, flushed to disk and renamed over the previous one (write_atomically), so the
// last good checkpoint stays until the new one is complete, and a run killed at any moment
// resumes from a whole checkpoint. A truncated, corrupted, foreign or older file is a
// one-line error that says which.
#pragma once

#include <filesystem>
#include <vn/plugin.hpp>

#include "train/trainer.hpp"

namespace vn::host {

void write_checkpoint(const std::filesystem::path& run_folder, const TrainerState& state, const Agent& agent,
                      const ReplayBuffer& buffer);

// The trainer's and the agent's sections and an empty "policy" one, into FOLDER/checkpoint.bin
// (made if need be): the policy that vnhost eval flies, without the buffer a resumed run needs
// (run.keep_best); read_checkpoint with a buffer refuses it in one line that says so.
void write_policy(const std::filesystem::path& folder, const TrainerState& state, const Agent& agent);

// False when the folder has no checkpoint; otherwise restores the state, the agent and,
// unless `buffer` is null (evaluation needs none), the buffer, or throws.
bool read_checkpoint(const std::filesystem::path& run_folder, TrainerState& state, Agent& agent, ReplayBuffer* buffer);

}  // namespace vn::host
