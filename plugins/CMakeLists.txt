add_subdirectory(ipopt)
add_subdirectory(interior_point)
