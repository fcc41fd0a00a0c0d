#pragma once
// Why the real-time loop holds a session (lab/session_loop.h): while held, the session's
// clock stands still and no physics step runs; nothing logged so far is touched.

namespace balance::lab {

enum class Hold {
  None,
  DeviceLost,    // the subject's device was unplugged: wait for it
  DeviceBack,    // it is back: the experimenter's Resume goes on
  Experimenter,  // the experimenter's Pause in the one-trial console (`balancelab window`)
};

}  // namespace balance::lab
