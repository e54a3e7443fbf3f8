# Warnings on everywhere; -Werror when QUERN_WERROR is set (CI sets it).
add_library(quern_warnings INTERFACE)
target_compile_options(quern_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                       -Wno-sign-conversion)
if(QUERN_WERROR)
  target_compile_options(quern_warnings INTERFACE -Werror)
endif()

add_library(quern_sanitize INTERFACE)
if(QUERN_SANITIZE)
  target_compile_options(quern_sanitize INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer)
  target_link_options(quern_sanitize INTERFACE -fsanitize=address,undefined)
endif()
