# surge_core: the case model, case/part file I/O (HDF5), VTK output, errors.
file(GLOB SURGE_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(surge_core STATIC ${SURGE_CORE_SOURCES})
target_include_directories(surge_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(surge_core
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json PkgConfig::HDF5 ZLIB::ZLIB
  PRIVATE tinyxml2::tinyxml2 VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
target_compile_definitions(surge_core PUBLIC SURGE_VERSION="${PROJECT_VERSION}")
