# A user's project: finds the installed punchkit package and links its target.
cmake_minimum_required(VERSION 3.25)
project(punchkit_example LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(punchkit REQUIRED)
add_executable(paper_case paper_case.cpp)
target_link_libraries(paper_case PRIVATE punchkit::punchkit)
