#pragma once
// Fixture helpers shared by the window and command-line tests of ui/ and lab/: a short
// protocol, the frames of a frames folder (the temporary paths: tests/temp_files.h).

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "tests/temp_files.h"

namespace balance::testing {

// A short protocol of the ball on a see-saw under angle control: the stick (or the model)
// sets the see-saw's angle, so the ball rolls slowly and stays on for the whole trial
// whatever the input does; short phases; one block of one condition (visual delay 0.1 s).
struct SeeSawProtocol {
  std::string study = "short";
  std::string version = "1";
  std::string subject_fields;  // the [subject] fields' TOML array, e.g. ["age"]; empty: none
  std::string duration = "1.0", countdown = "0.3", feedback = "0.2", rest = "0.1";  // s
  std::string gain = "0.02";  // rad at full deflection
  std::string model;          // the [defaults.model] table's lines; empty: none
  int repetitions = 2;
  std::string instructions;  // empty: none
  std::string condition;     // the condition's name; empty: none given
};

inline std::string seeSawProtocol(const SeeSawProtocol& p) {
  std::string t = "[study]\nname = \"" + p.study + "\"\nversion = \"" + p.version + "\"\n";
  if (!p.subject_fields.empty()) t += "[subject]\nfields = " + p.subject_fields + "\n";
  t += "[defaults]\nplant = \"ball-beam\"\nactuation = \"angle\"\nduration = " + p.duration +
       "\ncountdown = " + p.countdown + "\nfeedback = " + p.feedback + "\nrest = " + p.rest +
       "\ninitial = { x = 0.05 }\ninput = { device = \"any\", gain = " + p.gain +
       " }\nsuccess = { mode = \"survive\" }\n";
  if (!p.model.empty()) t += "[defaults.model]\n" + p.model;
  t += "[[blocks]]\nname = \"only\"\nrepetitions = " + std::to_string(p.repetitions) + "\n";
  if (!p.instructions.empty()) t += "instructions = \"" + p.instructions + "\"\n";
  t += "[[blocks.conditions]]\n";
  if (!p.condition.empty()) t += "name = \"" + p.condition + "\"\n";
  return t + "visual_delay = 0.1\n";
}

// Frame i of a frames folder (`render --out DIR`, `run --frames DIR`): DIR/frame_NNNNNN.png.
inline std::string framePng(const std::string& dir, int i) {
  char name[32];
  std::snprintf(name, sizeof name, "/frame_%06d.png", i);
  return dir + name;
}

}  // namespace balance::testing
