# The face tracker's libraries (lib/src/tracking), as Debian installs them: dlib (libdlib-dev)
# and FFmpeg (libavformat-dev, libavcodec-dev, libswscale-dev), found through pkg-config.
# Included by lib/CMakeLists.txt and by the installed fapkitConfig.cmake (a static fapkit carries
# them into the consumer's link line). Needs find_package(PkgConfig) first.
pkg_check_modules(DLIB REQUIRED IMPORTED_TARGET GLOBAL dlib-1)
pkg_check_modules(FFMPEG REQUIRED IMPORTED_TARGET GLOBAL libavformat libavcodec libswscale libavutil)
# Debian's dlib-1.pc names its own dependencies (BLAS, LAPACK, libpng, ...) as file paths, which
# pkg-config reports as linker flags, placed before the objects that need them: link them as
# libraries instead.
set(dlib_dependencies ${DLIB_LDFLAGS_OTHER})
list(FILTER dlib_dependencies INCLUDE REGEX "\\.(so|a)$")
set_property(TARGET PkgConfig::DLIB APPEND PROPERTY INTERFACE_LINK_LIBRARIES ${dlib_dependencies})
