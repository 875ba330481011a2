// The contract check after a stage the page replaced with its own code (house
// rule 4: checked once, where the student's data enters the pipeline). It catches
// what would corrupt the stages after it, and says which stream, which element
// and what was expected.
#pragma once
#include <string>

#include "pipeline/frame.h"
#include "pipeline/options.h"

namespace easel {

// True when the frame is fit for the stages after `stage`; otherwise false with
// a message such as "after the screen stage: drawTris[37] = 9001 is past the last
// vertex (the frame has 812 vertices)".
bool check_after_stage(const Frame& f, Stage stage, std::string& message);

}  // namespace easel
