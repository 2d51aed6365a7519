# core/orientation: sources of this module (added to armrehab_core).
target_sources(armrehab_core PRIVATE
)
