#pragma once
// `easel farm`: renders a sequence on a Slurm cluster as a job array (sbatch --array), one task per chunk
// of frames, each task running `easel render --frames CHUNK --resume`. Easel schedules nothing itself.
//
// The job folder (--job-dir, default the output's folder) holds easel_farm.json (the manifest: scene,
// output pattern, frames, chunks, job ids), the job scripts and the tasks' logs.
#include "options.h"

#include <string>
#include <vector>

namespace easel::app {

// Chunk specs ("A-B:STEP") covering `frames` (ascending, one step apart) in runs of at most `chunk`
// frames; frames that are not one step apart start a new chunk.
std::vector<std::string> chunkSpecs(const std::vector<int>& frames, int step, int chunk);

// Frames as compact ranges for messages: "1-4, 7, 9-10".
std::string describeFrames(const std::vector<int>& frames);

// The `farm` command (submit, status, collect). Returns the exit code: collect returns 3 when frames are
// missing (and were not resubmitted).
int runFarm(const Options& o);

} // namespace easel::app
