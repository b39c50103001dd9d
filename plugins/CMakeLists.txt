add_subdirectory(ipopt)
