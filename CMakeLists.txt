cmake_minimum_required(VERSION 3.22)
project(mdn VERSION 0.1.0 LANGUAGES C CXX)
include(GNUInstallDirs)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(MDN_WITH_TORCH "Build the learned methods (needs LibTorch)" ON)
option(MDN_BUILD_TESTS "Build the GoogleTest suite" ON)
option(MDN_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(MDN_BUILD_FUZZ "Build libFuzzer targets (clang only)" OFF)
option(MDN_SANITIZE "Build with address and undefined-behaviour sanitizers" OFF)

if(MDN_BUILD_FUZZ)  # coverage instrumentation in the libraries too, or the fuzzer is blind inside the parsers
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(MDN_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBZIP REQUIRED IMPORTED_TARGET libzip)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
pkg_check_modules(CGIF REQUIRED IMPORTED_TARGET cgif)
find_package(Threads REQUIRED)
find_package(ZLIB REQUIRED)

add_compile_options(-Wall -Wextra -Wno-unused-parameter)

# ---- the libraries ------------------------------------------------------------------------------
# mdn_core: the public surface (include/mdn/mdn.hpp: clips, layouts, methods, streams, errors, I/O)
# and everything below it: core, io, data, noise, filters, denoise. Eigen is its one public
# dependency; the readers' libraries (libzip, zlib) and JSON are private to it.
file(GLOB MDN_CORE_SOURCES CONFIGURE_DEPENDS
  src/mdn/core/*.cpp src/mdn/io/*.cpp src/mdn/data/*.cpp src/mdn/noise/*.cpp
  src/mdn/filters/*.cpp src/mdn/denoise/*.cpp src/mdn/util/*.cpp src/mdn/feet/*.cpp)
add_library(mdn_core STATIC ${MDN_CORE_SOURCES})
target_include_directories(mdn_core PUBLIC $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/src> $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(mdn_core PUBLIC Eigen3::Eigen Threads::Threads ${CMAKE_DL_LIBS}
  PRIVATE nlohmann_json::nlohmann_json fmt::fmt PkgConfig::LIBZIP ZLIB::ZLIB)
# The libraries the C API and the Python module link into shared objects are position-independent.
set_target_properties(mdn_core PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME mdn)
set_property(SOURCE src/mdn/util/install_paths.cpp APPEND PROPERTY COMPILE_DEFINITIONS
  MDN_VERSION="${PROJECT_VERSION}" MDN_SOURCE_MODELS="${CMAKE_SOURCE_DIR}/models")
# mdn_eval: metrics, protocols, tables. mdn_viz: plots, renders, the report (cairo, cgif).
file(GLOB MDN_EVAL_SOURCES CONFIGURE_DEPENDS src/mdn/eval/*.cpp)
add_library(mdn_eval STATIC ${MDN_EVAL_SOURCES})
target_link_libraries(mdn_eval PUBLIC mdn_core nlohmann_json::nlohmann_json PRIVATE fmt::fmt)
set_target_properties(mdn_eval PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME eval)
file(GLOB MDN_VIZ_SOURCES CONFIGURE_DEPENDS src/mdn/viz/*.cpp)
add_library(mdn_viz STATIC ${MDN_VIZ_SOURCES})
target_link_libraries(mdn_viz PUBLIC mdn_eval PRIVATE fmt::fmt PkgConfig::CAIRO PkgConfig::CGIF ZLIB::ZLIB)
# The report's 3D viewer: viewer/src/viewer.js bundled with three.js into one script by esbuild,
# both npm packages pinned in viewer/package-lock.json and installed by scripts/setup.sh. The
# pages read the bundle at run time (viz/viewer_page.hpp); without the packages the viewer is
# left out of the build and the pages say so.
set(MDN_VIEWER_BUNDLE ${CMAKE_BINARY_DIR}/viewer/viewer.js)
set(MDN_ESBUILD ${CMAKE_SOURCE_DIR}/viewer/node_modules/.bin/esbuild)
if(EXISTS ${MDN_ESBUILD})
  file(GLOB MDN_VIEWER_SOURCES CONFIGURE_DEPENDS viewer/src/*.js)
  add_custom_command(OUTPUT ${MDN_VIEWER_BUNDLE}
    COMMAND ${MDN_ESBUILD} src/viewer.js --bundle --minify --format=iife --legal-comments=eof "--banner:js=/*! mdn viewer. Bundles three.js (MIT License, Copyright 2010-2026 Three.js Authors) and fflate (MIT License, Copyright 2026 Arjun Barrett). */" --log-level=warning --outfile=${MDN_VIEWER_BUNDLE}
    DEPENDS ${MDN_VIEWER_SOURCES} ${CMAKE_SOURCE_DIR}/viewer/package-lock.json
    WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}/viewer
    COMMENT "Bundling the 3D viewer (three.js)"
    VERBATIM)
  add_custom_target(mdn_viewer_bundle ALL DEPENDS ${MDN_VIEWER_BUNDLE})
else()
  message(STATUS "mdn: the 3D viewer is left out (no viewer/node_modules: run scripts/setup.sh)")
endif()
set_property(SOURCE src/mdn/viz/viewer_page.cpp APPEND PROPERTY COMPILE_DEFINITIONS MDN_VIEWER_BUNDLE="${MDN_VIEWER_BUNDLE}")
# mdn_base: all of the above, for the command, the tests and the benchmarks.
add_library(mdn_base INTERFACE)
target_link_libraries(mdn_base INTERFACE mdn_core mdn_eval mdn_viz nlohmann_json::nlohmann_json fmt::fmt)
target_compile_definitions(mdn_base INTERFACE MDN_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# ---- libmdn_torch: the prior, the neural denoisers, training ---------------------------------
if(MDN_WITH_TORCH)
  find_package(Torch REQUIRED)
  file(GLOB MDN_TORCH_SOURCES CONFIGURE_DEPENDS src/mdn/nn/*.cpp src/mdn/train/*.cpp src/mdn/learned/*.cpp)
  if(NOT MDN_TORCH_SOURCES)
    set(MDN_TORCH_SOURCES ${CMAKE_SOURCE_DIR}/src/mdn/nn/torch_threads.cpp)
  endif()
  add_library(mdn_torch STATIC ${MDN_TORCH_SOURCES})
  find_library(MDN_GLOG glog REQUIRED)  # train/data_parallel.cpp quiets c10d's glog lines (libgoogle-glog-dev)
  target_link_libraries(mdn_torch PUBLIC mdn_eval ${TORCH_LIBRARIES} PRIVATE fmt::fmt ${MDN_GLOG})
  set_target_properties(mdn_torch PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME learned)
  target_compile_definitions(mdn_torch PUBLIC MDN_WITH_TORCH=1)
  target_compile_options(mdn_torch PRIVATE -Wno-unused-variable -Wno-sign-compare)
  target_precompile_headers(mdn_torch PRIVATE <torch/torch.h>)
  set(MDN_LIBS mdn_torch mdn_base)
else()
  set(MDN_LIBS mdn_base)
endif()

# ---- the mdn command ---------------------------------------------------------------------------
file(GLOB MDN_APP_SOURCES CONFIGURE_DEPENDS apps/mdn/*.cpp)
if(NOT MDN_WITH_TORCH)
  list(FILTER MDN_APP_SOURCES EXCLUDE REGEX "cmd_(train_prior|eval_prior|train_denoiser|train_contacts|ensemble)\\.cpp$")
endif()
add_executable(mdn ${MDN_APP_SOURCES})
target_link_libraries(mdn PRIVATE ${MDN_LIBS} CLI11::CLI11 ZLIB::ZLIB)
if(MDN_WITH_TORCH)
  # mdn_torch's precompiled <torch/torch.h> (38 s and 570 MB a copy), valid here because this
  # target compiles with the library's -fPIC too (-Winvalid-pch says so if it ever is not).
  target_precompile_headers(mdn REUSE_FROM mdn_torch)
  target_compile_options(mdn PRIVATE -fPIC -Winvalid-pch)
endif()

# ---- the bindings: the C API (libmdn.so) and the Python module --------------------------------
# Both link the static libraries above into one shared object and export only their own surface.
# (Not in the fuzz preset, which builds only the fuzz targets' libraries.)
if(NOT MDN_BUILD_FUZZ)
add_library(mdn_c SHARED bindings/c/mdn_c.cpp)
target_link_libraries(mdn_c PRIVATE ${MDN_LIBS})
target_compile_definitions(mdn_c PRIVATE MDN_BUILDING_C_API)
set_target_properties(mdn_c PROPERTIES OUTPUT_NAME mdn EXPORT_NAME c VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_link_options(mdn_c PRIVATE -Wl,--exclude-libs,ALL)
target_include_directories(mdn_c INTERFACE $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)

# The module is built for Debian's Python (it has numpy; pybind11 comes from python3-pybind11),
# not for another python3 that may be first on PATH. -DPython3_EXECUTABLE=... picks another.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(Python3 COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG QUIET)
if(pybind11_FOUND AND Python3_FOUND AND NOT MDN_SANITIZE AND NOT MDN_BUILD_FUZZ)  # an instrumented module does not load into python
  pybind11_add_module(mdn_python MODULE bindings/python/mdn_python.cpp)
  target_link_libraries(mdn_python PRIVATE ${MDN_LIBS})
  target_link_options(mdn_python PRIVATE -Wl,--exclude-libs,ALL)
  set_target_properties(mdn_python PROPERTIES OUTPUT_NAME mdn LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
  set(MDN_PYTHON_MODULE ON)
else()
  message(STATUS "mdn: the Python module is left out (no pybind11-dev / python3-dev: run scripts/setup.sh)")
endif()

# ---- cmake --install: the command, the libraries, the public headers, the models, the package ----
set(MDN_INSTALL_MODELS ${CMAKE_INSTALL_DATADIR}/mdn/models)
set(MDN_INSTALL_CMAKE ${CMAKE_INSTALL_LIBDIR}/cmake/mdn)
set(MDN_INSTALL_PYTHON ${CMAKE_INSTALL_LIBDIR}/python3/dist-packages)
install(TARGETS mdn RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS mdn_core mdn_eval mdn_c EXPORT mdnTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(EXPORT mdnTargets NAMESPACE mdn:: DESTINATION ${MDN_INSTALL_CMAKE})
if(MDN_WITH_TORCH)
  install(TARGETS mdn_torch EXPORT mdnLearnedTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(EXPORT mdnLearnedTargets NAMESPACE mdn:: DESTINATION ${MDN_INSTALL_CMAKE})
  install(FILES src/mdn/learned/register_learned.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/mdn/learned)
endif()
# The public headers and the headers they include (the folders mdn_core builds from).
install(FILES include/mdn/mdn.hpp include/mdn/mdn.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/mdn)
foreach(dir core io data noise filters denoise util feet)
  install(DIRECTORY src/mdn/${dir} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/mdn FILES_MATCHING PATTERN "*.hpp")
endforeach()
file(GLOB MDN_SHIPPED_MODELS ${CMAKE_SOURCE_DIR}/models/*.pt ${CMAKE_SOURCE_DIR}/models/*.json)
install(FILES ${MDN_SHIPPED_MODELS} DESTINATION ${MDN_INSTALL_MODELS})
if(TARGET mdn_viewer_bundle)
  install(FILES ${MDN_VIEWER_BUNDLE} DESTINATION ${CMAKE_INSTALL_DATADIR}/mdn/viewer)
endif()
if(MDN_PYTHON_MODULE)
  install(TARGETS mdn_python LIBRARY DESTINATION ${MDN_INSTALL_PYTHON})
endif()
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/mdnConfig.cmake.in ${CMAKE_BINARY_DIR}/mdnConfig.cmake
  INSTALL_DESTINATION ${MDN_INSTALL_CMAKE} PATH_VARS MDN_INSTALL_MODELS)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/mdnConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/mdnConfig.cmake ${CMAKE_BINARY_DIR}/mdnConfigVersion.cmake DESTINATION ${MDN_INSTALL_CMAKE})
configure_file(cmake/mdn.pc.in ${CMAKE_BINARY_DIR}/mdn.pc @ONLY)
install(FILES ${CMAKE_BINARY_DIR}/mdn.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
endif()

if(MDN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(MDN_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(MDN_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()
