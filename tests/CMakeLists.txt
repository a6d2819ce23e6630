find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB MDN_BASE_TESTS CONFIGURE_DEPENDS core/*.cpp io/*.cpp data/*.cpp noise/*.cpp filters/*.cpp
  eval/*.cpp viz/*.cpp denoise/*.cpp feet/*.cpp)
add_executable(mdn_tests ${MDN_BASE_TESTS} support/test_support.cpp)
target_include_directories(mdn_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mdn_tests PRIVATE mdn_base PkgConfig::CAIRO GTest::gtest GTest::gtest_main)
target_compile_definitions(mdn_tests PRIVATE MDN_BINARY="$<TARGET_FILE:mdn>" MDN_TEST_SUPPORT_DIR="${CMAKE_CURRENT_SOURCE_DIR}/support")
gtest_discover_tests(mdn_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)

if(MDN_WITH_TORCH)
  file(GLOB MDN_TORCH_TESTS CONFIGURE_DEPENDS nn/*.cpp train/*.cpp learned/*.cpp)
  if(MDN_TORCH_TESTS)
    add_executable(mdn_torch_tests ${MDN_TORCH_TESTS} support/test_support.cpp support/torch_models.cpp)
    target_include_directories(mdn_torch_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(mdn_torch_tests PRIVATE mdn_torch mdn_base GTest::gtest GTest::gtest_main)
    target_compile_definitions(mdn_torch_tests PRIVATE MDN_BINARY="$<TARGET_FILE:mdn>")
    target_precompile_headers(mdn_torch_tests REUSE_FROM mdn_torch)  # see ../CMakeLists.txt's mdn
    target_compile_options(mdn_torch_tests PRIVATE -fPIC -Winvalid-pch)
    gtest_discover_tests(mdn_torch_tests DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT 1800)
  endif()
endif()

# The command-line contract: exit codes and one-line errors, run through the real binary.
file(GLOB MDN_CLI_TESTS CONFIGURE_DEPENDS cli/*.cpp)
add_executable(mdn_cli_tests ${MDN_CLI_TESTS} support/test_support.cpp)
target_include_directories(mdn_cli_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mdn_cli_tests PRIVATE mdn_base GTest::gtest GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(mdn_cli_tests PRIVATE MDN_BINARY="$<TARGET_FILE:mdn>" MDN_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(mdn_cli_tests mdn)
gtest_discover_tests(mdn_cli_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)

# The architecture: the layering of src/mdn, the public headers' dependencies, and a program that
# uses only the public surface and links only mdn_core.
add_test(NAME Architecture.Layering COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/architecture/check_layering.py ${CMAKE_SOURCE_DIR})
add_test(NAME Architecture.PublicHeadersIncludeNoPrivateDependency
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/architecture/check_public_headers.sh ${CMAKE_CXX_COMPILER} ${CMAKE_SOURCE_DIR}
          "$<TARGET_PROPERTY:Eigen3::Eigen,INTERFACE_INCLUDE_DIRECTORIES>")
add_executable(public_api_consumer architecture/public_api_consumer.cpp)
target_link_libraries(public_api_consumer PRIVATE mdn_core)
add_test(NAME Architecture.AProgramOnThePublicSurfaceAlone COMMAND public_api_consumer ${CMAKE_CURRENT_BINARY_DIR})

# The 3D viewer of the report pages in headless Chromium (viewer/test/browser_test.mjs; skipped,
# saying why, without Chromium, the viewer's npm packages or the shared data).
find_program(MDN_NODE node)
if(MDN_NODE)
  add_test(NAME Viewer.InHeadlessChromium
    COMMAND ${MDN_NODE} ${CMAKE_SOURCE_DIR}/viewer/test/browser_test.mjs --mdn $<TARGET_FILE:mdn> --work ${CMAKE_CURRENT_BINARY_DIR}/viewer_browser)
else()
  add_test(NAME Viewer.InHeadlessChromium COMMAND bash -c "echo 'SKIPPED: no node on PATH (scripts/setup.sh installs it)'; exit 77")
endif()
set_tests_properties(Viewer.InHeadlessChromium PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900)

# The C API from C: every function with good and bad arguments (also under the sanitizer presets).
add_executable(c_api_test capi/c_api_test.c)
target_link_libraries(c_api_test PRIVATE mdn_c m)
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/capi_work)
add_test(NAME CApi.EveryFunctionAndErrorPath COMMAND c_api_test ${CMAKE_CURRENT_BINARY_DIR}/capi_work)

# The Python module from the build tree, against the command (tests/python/test_mdn.py), and the
# installed package: cmake --install to a fresh prefix, then the consumer project, the C test and
# the Python test against it (tests/install/install_test.sh). The README's examples are the
# consumer's and the Python test's programs; check_readme_examples.py holds the README to them.
set(MDN_TEST_DATA ${CMAKE_SOURCE_DIR}/../shared/data)
if(MDN_PYTHON_MODULE)
  add_test(NAME Python.ModuleFromTheBuildTree
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/python/test_mdn.py $<TARGET_FILE:mdn> ${CMAKE_CURRENT_BINARY_DIR}/python_work ${MDN_TEST_DATA})
  set_tests_properties(Python.ModuleFromTheBuildTree PROPERTIES ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python" TIMEOUT 900)
  if(NOT MDN_SANITIZE)
    add_test(NAME Install.PackageConsumerCAndPythonAgainstAPrefix
      COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/install_test.sh ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/install_work ${MDN_TEST_DATA})
    set_tests_properties(Install.PackageConsumerCAndPythonAgainstAPrefix PROPERTIES TIMEOUT 1200)
  endif()
endif()
# `mdn stream` driven over pipes by a second process (tests/cli/stream_pipe_test.py).
add_test(NAME Stream.PipedFramesInTimeAndEqualToTheOfflineRun
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/stream_pipe_test.py $<TARGET_FILE:mdn> ${CMAKE_CURRENT_BINARY_DIR}/stream_work ${MDN_TEST_DATA})
set_tests_properties(Stream.PipedFramesInTimeAndEqualToTheOfflineRun PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)
add_test(NAME Architecture.ReadmeExamplesAreTheTestedPrograms
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/architecture/check_readme_examples.py ${CMAKE_SOURCE_DIR})
