# Finds OpenImageIO through its CMake config and defines OpenImageIO::OpenImageIO.
# Debian bookworm's config lists /usr/include/opencv4 among the include folders (from its OpenCV
# plugin) although nothing spectrace includes needs OpenCV; drop include folders that do not exist
# instead of pulling in libopencv-dev.
find_package(OpenImageIO CONFIG QUIET)
if(TARGET OpenImageIO::OpenImageIO)
  foreach(target OpenImageIO::OpenImageIO OpenImageIO::OpenImageIO_Util)
    if(TARGET ${target})
      get_target_property(dirs ${target} INTERFACE_INCLUDE_DIRECTORIES)
      set(existing)
      foreach(d IN LISTS dirs)
        if(EXISTS "${d}")
          list(APPEND existing "${d}")
        endif()
      endforeach()
      set_target_properties(${target} PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${existing}")
    endif()
  endforeach()
endif()
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(OpenImageIO CONFIG_MODE)
