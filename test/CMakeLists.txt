find_package(GTest REQUIRED)
include(GoogleTest)

# Tests may include the library's private headers in src/.
function(pcl_gamma_add_gtest name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE pcl_gamma Boost::headers GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_compile_options(${name} PRIVATE ${PCL_GAMMA_WARNINGS})
  target_compile_definitions(${name} PRIVATE
    PCL_GAMMA_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    PCL_GAMMA_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

foreach(t test_predicates test_delaunay3d)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${t}.cpp) # TEMPORARY while the files are written
    pcl_gamma_add_gtest(${t} ${t}.cpp)
  endif()
endforeach()
