add_subdirectory(train)
add_subdirectory(mfal)
add_subdirectory(mfal-worker)
# The policy converter, installed as a command.
install(PROGRAMS convert_policy.py DESTINATION "${CMAKE_INSTALL_BINDIR}" RENAME mfal-convert-policy
        COMPONENT mfal_runtime)
