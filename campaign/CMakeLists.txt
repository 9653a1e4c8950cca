# surge_campaign: `surge campaign STUDY.xml`, a scale x boulder x position study driven through
# the other surge tools run as subprocesses (locally or through Slurm). docs/campaign.md.
file(GLOB SURGE_CAMPAIGN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(surge_campaign STATIC ${SURGE_CAMPAIGN_SOURCES})
target_include_directories(surge_campaign PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(surge_campaign PUBLIC surge_core tinyxml2::tinyxml2  # case_xml.hpp uses tinyxml2
  PRIVATE CLI11::CLI11 nlohmann_json::nlohmann_json)
# Where scripts/plot_displacement.py lives (the plots of results.csv).
target_compile_definitions(surge_campaign PRIVATE SURGE_SCRIPTS_DIR="${PROJECT_SOURCE_DIR}/scripts")
