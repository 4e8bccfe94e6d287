#pragma once
// The timeline: frame range, frames per second, play/pause, scrub, step, and keys for the selection's painted
// values and for style parameters. Time changes go through Editor::setFrame (keys are evaluated there).
#include "edit/editor.h"

namespace easel {

class TimelinePanel {
  public:
    // Draws the panel; `paramName` of `paramTarget` ("style" or "material:<i>") is the parameter offered for
    // keying (the last one edited).
    void draw(Editor& editor, const std::string& paramTarget, const std::string& paramName);
    // Advances playback by wall-clock seconds; returns true while playing (the app keeps rendering).
    bool advance(Editor& editor, double seconds);
    bool playing() const { return playing_; }
    void togglePlay() { playing_ = !playing_, accumulated_ = 0.0; } // Space
    const std::string& message() const { return message_; }

  private:
    bool playing_ = false;
    double accumulated_ = 0.0;
    int interpolation_ = 1; // step, linear, smooth
    std::string message_;
    int range_[2] = {1, 120}; // the range and rate being typed, committed when the field is left
    float fps_ = 24.0f;
    bool editingRange_ = false;
};

} // namespace easel
