cmake_minimum_required(VERSION 3.25)
project(fapkit_consumer LANGUAGES CXX)
# A program that reads and converts FAP streams asks for the layers it uses: the tracker's
# libraries (dlib, FFmpeg) are then neither looked for nor linked.
find_package(fapkit REQUIRED COMPONENTS conversion)
foreach(tracker_library IN ITEMS PkgConfig::DLIB PkgConfig::FFMPEG fapkit::tracking fapkit::fapkit)
  if(TARGET ${tracker_library})
    message(FATAL_ERROR "find_package(fapkit COMPONENTS conversion) made ${tracker_library}")
  endif()
endforeach()
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE fapkit::conversion)
