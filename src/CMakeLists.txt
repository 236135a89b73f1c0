add_executable(quad_domains quad_domains.cpp)
target_link_libraries(quad_domains PRIVATE Quad_domains::Quad_domains)
install(TARGETS quad_domains RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
