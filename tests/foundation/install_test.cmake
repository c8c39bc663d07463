# The install tree works on its own (run by ctest with cmake -P):
#   STEP=install  cmake --install the build into PREFIX; the files are there
#   STEP=example  configure and build examples/third-party-simulator against
#                 PREFIX alone (find_package(mfal))
#   STEP=check    the installed mfal checks the example's manifest, and the
#                 example plugin exports only its entry symbol
#   STEP=list     the installed mfal lists the installed bundled plugins (all
#                 four kinds) with no MFAL_PLUGIN_PATH, and the example with it
#   STEP=c_example  build examples/c-simulator (pure C99, strict warnings as
#                 errors) against PREFIX, check both manifests, evaluate it
#                 against an independent Python integration (REFERENCE) and
#                 run its campaign
cmake_minimum_required(VERSION 3.25)

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  set(out "${out}" PARENT_SCOPE)
  set(err "${err}" PARENT_SCOPE)
endfunction()

function(expect_contains text needle)
  string(FIND "${text}" "${needle}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "expected '${needle}' in:\n${text}")
  endif()
endfunction()

set(mfal "${PREFIX}/bin/mfal")

if(STEP STREQUAL "install")
  file(REMOVE_RECURSE "${PREFIX}")
  run("${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${PREFIX}")
  foreach(f bin/mfal bin/mfal-worker include/mfal/base.h include/mfal/plugin.hpp include/mfal/cpp/simulator.hpp
          include/mfal/c/plugin.h include/mfal/c/config.h share/mfal/tools/convert_policy.py
          share/mfal/schemas/plugin-manifest.schema.json share/mfal/schemas/campaign.schema.json)
    if(NOT EXISTS "${PREFIX}/${f}")
      message(FATAL_ERROR "not installed: ${PREFIX}/${f}")
    endif()
  endforeach()
  file(GLOB_RECURSE configs "${PREFIX}/*/mfalConfig.cmake" "${PREFIX}/*/mfalConfigVersion.cmake")
  list(LENGTH configs n)
  if(NOT n EQUAL 2)
    message(FATAL_ERROR "package config files missing: ${configs}")
  endif()

elseif(STEP STREQUAL "example")
  file(REMOVE_RECURSE "${EXAMPLE_BUILD}")
  run("${CMAKE_COMMAND}" -S "${EXAMPLE_SRC}" -B "${EXAMPLE_BUILD}" -DCMAKE_BUILD_TYPE=Release
      "-DCMAKE_PREFIX_PATH=${PREFIX}" -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF)
  run("${CMAKE_COMMAND}" --build "${EXAMPLE_BUILD}")
  # It really used the install prefix.
  file(STRINGS "${EXAMPLE_BUILD}/CMakeCache.txt" mfal_dir REGEX "^mfal_DIR:")
  expect_contains("${mfal_dir}" "${PREFIX}/")

elseif(STEP STREQUAL "check")
  run("${CMAKE_COMMAND}" -E env --unset=MFAL_PLUGIN_PATH "${mfal}" plugins check "${EXAMPLE_BUILD}/spring.plugin.json")
  expect_contains("${out}" "parameters  2: stiffness in [0.5, 2] (default 1), damping in [0, 0.5] (default 0.1)")
  # x' = v + dt (-k x - c v + u) with x = 1, v = 0, k = 1, u = 0: v = -0.05, x = 1 - 0.05^2.
  expect_contains("${out}" "observation [0.9975, -0.05]")
  expect_contains("${out}" "'spring' passed every check")
  run(nm -D --defined-only "${EXAMPLE_BUILD}/libspring.so")
  string(REGEX MATCHALL "[^ \n]+\n" symbols "${out}")
  string(STRIP "${symbols}" symbols)
  if(NOT symbols STREQUAL "mfal_plugin_entry")
    message(FATAL_ERROR "the example exports more than its entry symbol:\n${out}")
  endif()

elseif(STEP STREQUAL "list")
  run("${CMAKE_COMMAND}" -E env --unset=MFAL_PLUGIN_PATH "${mfal}" plugins list --json)
  set(listed "")
  set(kinds "")
  string(JSON n LENGTH "${out}")
  math(EXPR last "${n} - 1")
  foreach(i RANGE ${last})
    string(JSON id GET "${out}" ${i} id)
    string(JSON kind GET "${out}" ${i} kind)
    string(JSON manifest GET "${out}" ${i} manifest)
    expect_contains("${manifest}" "${PREFIX}/")
    list(APPEND listed "${id}")
    list(APPEND kinds "${kind}")
  endforeach()
  list(REMOVE_DUPLICATES kinds)
  list(SORT kinds)
  if(NOT kinds STREQUAL "acquisition;controller;simulator;specification")
    message(FATAL_ERROR "the installed mfal lists kinds '${kinds}', not all four")
  endif()
  # Reference: the installed manifests, read independently.
  file(GLOB_RECURSE manifests "${PREFIX}/*.plugin.json")
  set(installed "")
  foreach(m IN LISTS manifests)
    file(READ "${m}" text)
    string(JSON id GET "${text}" id)
    list(APPEND installed "${id}")
  endforeach()
  list(SORT listed)
  list(SORT installed)
  if(NOT listed STREQUAL installed)
    message(FATAL_ERROR "listed: ${listed}\ninstalled: ${installed}")
  endif()
  run("${CMAKE_COMMAND}" -E env "MFAL_PLUGIN_PATH=${EXAMPLE_BUILD}" "${mfal}" plugins list)
  expect_contains("${out}" "spring ")
elseif(STEP STREQUAL "c_example")
  file(REMOVE_RECURSE "${EXAMPLE_BUILD}")
  run("${CMAKE_COMMAND}" -S "${EXAMPLE_SRC}" -B "${EXAMPLE_BUILD}" "-DCMAKE_PREFIX_PATH=${PREFIX}"
      -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF "-DCMAKE_C_FLAGS=-std=c99 -Wall -Wextra -pedantic -Werror")
  # No build type given: the example defaults itself to Release.
  file(STRINGS "${EXAMPLE_BUILD}/CMakeCache.txt" build_type REGEX "^CMAKE_BUILD_TYPE:")
  expect_contains("${build_type}" "=Release")
  run("${CMAKE_COMMAND}" --build "${EXAMPLE_BUILD}")
  foreach(level low high)
    run("${CMAKE_COMMAND}" -E env --unset=MFAL_PLUGIN_PATH "${mfal}" plugins check
        "${EXAMPLE_BUILD}/pendulum-${level}.plugin.json")
    expect_contains("${out}" "parameters  2: theta0 in [-1, 1] (default 0.5), damping in [0, 0.5] (default 0.1)")
    expect_contains("${out}" "'pendulum-${level}' passed every check")
    expect_contains("${out}" "episode     deterministic: 100 steps")
  endforeach()
  # The low level's one semi-implicit Euler step of 0.05 s from theta = 0.5,
  # omega = 0 (default damping 0.1): omega = -0.05 * 9.81 sin(0.5) = -0.235158,
  # theta = 0.5 + 0.05 omega = 0.488242.
  run("${mfal}" plugins check "${EXAMPLE_BUILD}/pendulum-low.plugin.json")
  expect_contains("${out}" "observation [0.488242, -0.235158]")
  set(env "${CMAKE_COMMAND}" -E env "MFAL_PLUGIN_PATH=${EXAMPLE_BUILD}")
  foreach(case "1;0;1;20" "0.3;0.5;0;1" "-0.9;0.05;1;20")
    list(GET case 0 theta0)
    list(GET case 1 damping)
    list(GET case 2 level)
    list(GET case 3 substeps)
    run(${env} "${mfal}" evaluate "${EXAMPLE_SRC}/campaign.json" --level ${level}
        --param theta0=${theta0} --param damping=${damping})
    string(JSON rho GET "${out}" robustness)
    run("${PYTHON}" "${REFERENCE}" ${theta0} ${damping} ${substeps})
    string(STRIP "${out}" expected)
    # CMake cannot compare floats: Python does, to 1e-12 relative.
    execute_process(COMMAND "${PYTHON}" -c
      "import sys; a, b = map(float, sys.argv[1:]); sys.exit(abs(a - b) > 1e-12 * max(1.0, abs(b)))"
      "${rho}" "${expected}" RESULT_VARIABLE same)
    if(NOT same EQUAL 0)
      message(FATAL_ERROR "pendulum (${case}): mfal says ${rho}, the Python reference ${expected}")
    endif()
  endforeach()
  file(REMOVE_RECURSE "${EXAMPLE_BUILD}/results")
  run(${env} "${mfal}" run "${EXAMPLE_SRC}/campaign.json" --out "${EXAMPLE_BUILD}/results" --quiet)
  file(READ "${EXAMPLE_BUILD}/results/summary.json" summary)
  expect_contains("${summary}" "pendulum-high")
else()
  message(FATAL_ERROR "unknown STEP '${STEP}'")
endif()
