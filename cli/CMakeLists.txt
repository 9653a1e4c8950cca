# The one `surge` executable; each subcommand lives in its library's cli_*.cpp.
add_executable(surge main.cpp)
target_link_libraries(surge PRIVATE surge_gencase surge_solver surge_post surge_campaign CLI11::CLI11)
