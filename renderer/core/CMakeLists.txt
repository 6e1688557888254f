add_library(lucent_core STATIC error.cpp bounded_json.cpp file_resolver.cpp)
target_include_directories(lucent_core PUBLIC ${PROJECT_SOURCE_DIR}/renderer)
