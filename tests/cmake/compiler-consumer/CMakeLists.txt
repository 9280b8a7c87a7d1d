# A program that compiles shaders itself, against an installed Prism: the
# compiler component, and the shader library found through the package.
cmake_minimum_required(VERSION 3.20)
project(PrismCompilerConsumer LANGUAGES CXX)

find_package(Prism CONFIG REQUIRED COMPONENTS compiler)

add_executable(compile-shader main.cpp)
target_link_libraries(compile-shader PRIVATE Prism::tools)
