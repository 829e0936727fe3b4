#pragma once
// Submitting a compiled frame and timing its passes honestly.
//
// None: one submission, no per-pass times (a frame on a CPU driver when not
// profiling). Timestamps: one submission, vkCmdWriteTimestamp2 around each pass
// (true on GPUs). PerPassSubmit: one submission per pass, each waited on and
// timed by the wall clock: true on CPU drivers such as lavapipe, whose
// timestamps are clock reads at queue flush and so land on the wrong pass (and
// each costs a flush). The graph's barriers stay valid across submissions to
// the one queue.
#include "engine/render/executor.hpp"

#include <optional>
#include <vector>

namespace snell::render {

enum class PassTimingMode { None, Timestamps, PerPassSubmit };
const char* to_string(PassTimingMode m);  // "none" | "timestamps" | "per-pass-submit"
// The profiling mode that is honest on this device.
PassTimingMode profiling_mode_for(const vk::Context& ctx);
// An ordinary frame, one submission: Timestamps where they are real (a GPU),
// else None, so a CPU driver pays for no queries nobody can use.
PassTimingMode whole_frame_mode_for(const vk::Context& ctx);

struct SubmittedFrame {
  std::vector<PassTiming> passes;  // gpu_ms per the mode
  double frame_ms = 0;  // submit to fence, summed over the frame's submissions (recording excluded)
};

// Records and submits the frame (its imported resources already bound to the
// executor) and waits for it. With PerPassSubmit and `alone`, only that pass
// is timed, in a submission of its own between one for the passes before it
// and one for the rest (the others' gpu_ms are 0): the check that splitting
// every pass does not change what each costs.
SubmittedFrame submit_frame(const vk::Context& ctx, Executor& executor, const graph::Graph& g,
                            const graph::CompiledGraph& c, PassTimingMode mode,
                            std::optional<uint32_t> alone = std::nullopt);

} // namespace snell::render
