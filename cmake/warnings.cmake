# Warnings for project code: all on, and errors. Third-party headers come in as system includes.
add_library(cograsp_warnings INTERFACE)
target_compile_options(cograsp_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion-null
                                                  -Wnon-virtual-dtor -Werror)
