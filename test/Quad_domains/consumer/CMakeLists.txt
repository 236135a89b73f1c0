# A project of a user's, built against an installed Quad_domains only (consumer_test.cmake).
cmake_minimum_required(VERSION 3.16)
project(Quad_domains_consumer LANGUAGES CXX)
find_package(Quad_domains 0.1 REQUIRED)
add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE Quad_domains::Quad_domains)
