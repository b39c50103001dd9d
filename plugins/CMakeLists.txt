add_subdirectory(ipopt)
add_subdirectory(interior_point)
add_subdirectory(analytic)
add_subdirectory(dart_robot)
