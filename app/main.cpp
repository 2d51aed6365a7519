// SPDX-License-Identifier: GPL-3.0-or-later
// armrehab: the clinician's desktop application.
#include "ui/gui_main.h"

int main(int argc, char** argv) { return armrehab::ui::runGuiApplication(argc, argv); }
