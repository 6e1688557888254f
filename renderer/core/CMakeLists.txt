add_library(lucent_core STATIC error.cpp bounded_json.cpp content_hash.cpp file_resolver.cpp number_text.cpp bake_settings.cpp)
target_link_libraries(lucent_core PRIVATE OpenSSL::Crypto)
target_include_directories(lucent_core PUBLIC ${PROJECT_SOURCE_DIR}/renderer)
