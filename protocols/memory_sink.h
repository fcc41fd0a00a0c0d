#pragma once
// A TrialSink that keeps everything in memory: for tests of protocols and the state machine
// without a database.

#include <map>
#include <string>
#include <vector>

#include "protocols/trial_sink.h"

namespace balance::protocols {

class MemorySink final : public TrialSink {
 public:
  struct Trial {
    TrialInfo info;
    std::vector<sim::StepRecord> samples;
    std::vector<FrameRecord> frames;
    std::vector<EventRecord> events;
    TrialResult result;
    bool ended = false;
  };

  std::int64_t beginSession(const SessionInfo& s) override {
    session = s;
    session_started = true;
    return 1;
  }
  std::int64_t beginTrial(const TrialInfo& t) override {
    trials.push_back(Trial{t, {}, {}, {}, {}, false});
    in_trial = true;
    return static_cast<std::int64_t>(trials.size());
  }
  void sample(const sim::StepRecord& r) override { trials.back().samples.push_back(r); }
  void frame(const FrameRecord& f) override { trials.back().frames.push_back(f); }
  void event(const EventRecord& e) override {
    if (in_trial) {
      trials.back().events.push_back(e);
    } else {
      session_events.push_back(e);
    }
  }
  void endTrial(const TrialResult& r) override {
    trials.back().result = r;
    trials.back().ended = true;
    in_trial = false;
  }
  void endSession(const std::string& s) override { status = s; }

  SessionInfo session;
  bool session_started = false;
  bool in_trial = false;
  std::vector<Trial> trials;
  std::vector<EventRecord> session_events;
  std::string status;  // empty until endSession
};

}  // namespace balance::protocols
