# The flags of the sanitizer tree (MFAL_SANITIZE=ON, configured by ctest's
# sanitize_build, see MfalSanitize.cmake): every object of the host, the
# plugins and the tests under AddressSanitizer and UndefinedBehaviorSanitizer,
# any UB report fatal. -O0 compiles in half the time of -O1, but Eigen's
# expression templates at -O0 run the numerical code 40-190x slower than the
# Release tests (mfal_test_model: 87 s of CPU against 2.3 s), so the folders
# of that code (MFAL_SANITIZE_O1_DIRS) get -O1 (mfal_sanitize_o1, called once
# every target exists).
set(sanitize -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
add_compile_options(${sanitize} -O0 -g0)
add_link_options(${sanitize})
set(MFAL_SANITIZE_O1_DIRS core/model core/acquisition plugins/acquisitions plugins/controllers tools/train
  tests/model tests/acquisition)

function(mfal_sanitize_o1_dir dir)
  get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  foreach(target IN LISTS targets)
    get_target_property(type ${target} TYPE)
    if(NOT type STREQUAL "INTERFACE_LIBRARY" AND NOT type STREQUAL "UTILITY")
      target_compile_options(${target} PRIVATE -O1)  # after -O0: the last one counts
    endif()
  endforeach()
  get_property(subdirs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
  foreach(sub IN LISTS subdirs)
    mfal_sanitize_o1_dir(${sub})
  endforeach()
endfunction()

function(mfal_sanitize_o1)
  foreach(dir IN LISTS MFAL_SANITIZE_O1_DIRS)
    mfal_sanitize_o1_dir(${PROJECT_SOURCE_DIR}/${dir})
  endforeach()
endfunction()
