# mfal_configure_plugin(<target>)
#
# Makes a MODULE library a well-behaved mfal plugin: hidden visibility, a
# version script that exports `mfal_plugin_entry` and nothing else (the C++
# standard library's inline templates would otherwise leak out as weak
# symbols and interpose between plugins), and no undefined symbols — with
# the C maths library linked, since `-z defs` would otherwise reject a C
# plugin that calls sin() (C++ gets it through libstdc++).
# Used in-tree by mfal_add_plugin and installed with the SDK package, so a
# third-party plugin gets the same rules from find_package(mfal).
set_property(GLOBAL PROPERTY MFAL_PLUGIN_EXPORTS_MAP "${CMAKE_CURRENT_LIST_DIR}/plugin-exports.map")

function(mfal_configure_plugin target)
  get_property(exports_map GLOBAL PROPERTY MFAL_PLUGIN_EXPORTS_MAP)
  set_target_properties(${target} PROPERTIES
    C_VISIBILITY_PRESET hidden
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON)
  target_link_options(${target} PRIVATE "-Wl,--version-script=${exports_map}")
  # The sanitizer tree leaves the sanitizers' symbols to the executable's runtime.
  if(NOT MFAL_SANITIZE)
    target_link_options(${target} PRIVATE "-Wl,-z,defs")
  endif()
  set_property(TARGET ${target} APPEND PROPERTY LINK_DEPENDS "${exports_map}")
  if(UNIX AND NOT APPLE)
    target_link_libraries(${target} PRIVATE m)
  endif()
endfunction()
