# Preloaded by the sanitizer pass of tools/dev test (see keep_mesa.c).
keep_mesa_module = shared_module('litgl-keep-mesa', files('keep_mesa.c'), dependencies: [dl_dep])
