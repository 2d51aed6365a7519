# Address + undefined-behaviour sanitizers for the `asan` preset.
if(ARMREHAB_SANITIZE)
  # -O1 as AddressSanitizer recommends: at -O0 Eigen's fixed-size expressions are
  # not inlined and the virtual patient's simulation (2–3 s in the dev build) runs
  # for tens of minutes, longer than any test timeout.
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined -O1)
  add_link_options(-fsanitize=address,undefined)
endif()
