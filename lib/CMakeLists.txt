file(GLOB SCIAGRAPH_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/io/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/baselines/*.cpp)

add_library(sciagraph ${SCIAGRAPH_SOURCES})
add_library(sciagraph::sciagraph ALIAS sciagraph)
target_include_directories(sciagraph
  PUBLIC  ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# mpq_class as CGAL::Exact_rational makes Epeck safe to read from several threads (CGAL >= 5.4).
target_compile_definitions(sciagraph PUBLIC CGAL_USE_GMPXX=1)
target_compile_definitions(sciagraph PRIVATE SCIAGRAPH_DEFAULT_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
if(NOT SCIAGRAPH_THREADS)
  # Epeck without call_once guards (each first exact evaluation is a futex syscall otherwise).
  target_compile_definitions(sciagraph PUBLIC CGAL_HAS_NO_THREADS=1 SCIAGRAPH_NO_THREADS=1)
endif()
if(SCIAGRAPH_PARANOID)
  target_compile_definitions(sciagraph PUBLIC SCIAGRAPH_PARANOID=1)
endif()
target_link_libraries(sciagraph
  PUBLIC  CGAL::CGAL gmpxx gmp
  PRIVATE OpenMeshCore nlohmann_json::nlohmann_json TBB::tbb
          VTK::CommonCore VTK::CommonDataModel VTK::IOXML PNG::PNG Eigen3::Eigen)
target_compile_options(sciagraph PRIVATE -Wall -Wextra -Wno-unused-parameter)

# Ray-sampled shadows (baselines.h) trace through Embree when found, else through the own BVH.
option(SCIAGRAPH_EMBREE "Ray-sampled baseline through Embree 3 (libembree-dev) when found" ON)
if(SCIAGRAPH_EMBREE)
  find_package(embree 3 QUIET)
  if(embree_FOUND)
    target_compile_definitions(sciagraph PRIVATE SCIAGRAPH_HAS_EMBREE=1)
    target_link_libraries(sciagraph PRIVATE embree)
    message(STATUS "sciagraph: Embree ${EMBREE_VERSION} found (ray-sampled baseline)")
  else()
    message(STATUS "sciagraph: Embree 3 not found; the ray-sampled baseline uses the own BVH only")
  endif()
endif()
