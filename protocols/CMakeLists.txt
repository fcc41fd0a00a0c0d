# balance_protocols: protocol files, schedules, the trial state machine (issue 5).
