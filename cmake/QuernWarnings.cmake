# Warnings on everywhere; -Werror when QUERN_WERROR is set (CI sets it).
add_library(quern_warnings INTERFACE)
target_compile_options(quern_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                       -Wno-sign-conversion)
# GCC 12 reports -Wrestrict inside std::string's operator+ inlined into our code (GCC bug
# 105651, a false positive fixed in GCC 13).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(quern_warnings INTERFACE -Wno-restrict)
endif()
if(QUERN_WERROR)
  target_compile_options(quern_warnings INTERFACE -Werror)
endif()

add_library(quern_sanitize INTERFACE)
if(QUERN_SANITIZE)
  target_compile_options(quern_sanitize INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer)
  target_link_options(quern_sanitize INTERFACE -fsanitize=address,undefined)
endif()
