cmake_minimum_required(VERSION 3.25)
project(fapkit_whole_consumer LANGUAGES CXX)
# Without components: every layer, the tracker and its libraries with them.
find_package(fapkit REQUIRED)
foreach(target IN ITEMS fapkit::fapkit fapkit::tracking fapkit::streams PkgConfig::DLIB PkgConfig::FFMPEG)
  if(NOT TARGET ${target})
    message(FATAL_ERROR "find_package(fapkit) made no ${target}")
  endif()
endforeach()
