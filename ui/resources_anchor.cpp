// SPDX-License-Identifier: GPL-3.0-or-later
// A static library needs one translation unit; the icons and the compiled
// translations of armrehab_ui_resources are attached to it by Qt's resource system.
namespace armrehab::ui {
int resourcesAnchor() { return 0; }
}  // namespace armrehab::ui
