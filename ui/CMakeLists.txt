# balance_ui: renderer, window, input devices, ImGui console (issue 6).
