add_subdirectory(Core)
add_subdirectory(Filter)
add_subdirectory(Tool)
add_subdirectory(Python)
