# Bundled acquisitions plugins: one add_subdirectory per plugin.
add_subdirectory(common)
add_subdirectory(entropy-search)
add_subdirectory(mes)
add_subdirectory(ei)
add_subdirectory(lcb)
add_subdirectory(random)
add_subdirectory(failure-search)
