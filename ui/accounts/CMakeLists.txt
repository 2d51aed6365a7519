# Accounts: log-in, first run, user management, the logged-in session and the idle lock.
add_library(armrehab_ui_accounts STATIC
  account_dialogs.cpp
  account_dialogs.h
  account_session.cpp
  account_session.h
  accounts_controller.cpp
  accounts_controller.h
  accounts_logic.cpp
  accounts_logic.h
  idle_monitor.cpp
  idle_monitor.h
)
set_target_properties(armrehab_ui_accounts PROPERTIES AUTOMOC ON)
target_include_directories(armrehab_ui_accounts PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(armrehab_ui_accounts PUBLIC armrehab_db Qt6::Core Qt6::Sql Qt6::Widgets)
armrehab_set_warnings(armrehab_ui_accounts)
