# A program outside mdn's tree, built against an installed mdn: `find_package(mdn)` and its
# targets, as a user's project would. The suite configures it against a fresh `cmake --install`
# prefix (tests/install/install_test.sh). cmake -S examples/consumer -B build -DCMAKE_PREFIX_PATH=PREFIX
cmake_minimum_required(VERSION 3.22)
project(mdn_consumer LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 17)

find_package(mdn 0.1 REQUIRED)

add_executable(denoise_cpp denoise.cpp)
if(TARGET mdn::learned)  # the learned methods (LibTorch) where the installation has them
  target_link_libraries(denoise_cpp PRIVATE mdn::learned)
  target_compile_definitions(denoise_cpp PRIVATE WITH_LEARNED=1)
else()
  target_link_libraries(denoise_cpp PRIVATE mdn::mdn)
endif()

add_executable(denoise_c denoise.c)
target_link_libraries(denoise_c PRIVATE mdn::c)
