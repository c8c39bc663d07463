# Links with gold when the compiler driver accepts it (binutils ships it
# beside ld): the same output, in about half the CPU time of GNU ld on this
# tree's test executables, and a third on the sanitizer tree's, whose
# executables carry the ASan runtime (docs/performance.md#building).
# Included by the main project and by fuzz/, so every tree ctest builds
# links the same way; without gold, GNU ld links as before.
include(CheckLinkerFlag)
check_linker_flag(CXX -fuse-ld=gold MFAL_LINKER_GOLD)
if(MFAL_LINKER_GOLD)
  add_link_options(-fuse-ld=gold)
endif()
