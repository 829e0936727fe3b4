# The tests' own code at -O1: their files are mostly GoogleTest and
# nlohmann::json templates, which GCC 12 takes about twice as long to compile
# at -O3 (tests/scene/test_objects.cpp: 41 s against 20 s), and what they
# compute themselves (the references' quadratures) runs fast enough at -O1.
# The engine they test keeps the build type's flags. Later flags win, and
# these come after CMAKE_CXX_FLAGS_<CONFIG>.
if(CMAKE_BUILD_TYPE MATCHES "^(Release|RelWithDebInfo)$")
  add_compile_options(-O1)
endif()

# Each tests/<area>/ folder registers its own gtest executables with ctest.
file(GLOB _test_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(d ${_test_dirs})
  if(IS_DIRECTORY ${d} AND EXISTS ${d}/CMakeLists.txt)
    add_subdirectory(${d})
  endif()
endforeach()
