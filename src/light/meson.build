# src/light: the lighting equation, GL-free.  A static library, PIC because
# it is linked into liblitgl.so.
#
# -fno-math-errno / -fno-trapping-math: the library reads neither errno nor
# floating-point exception flags.  Results are unchanged: no value-changing
# (fast-math) option is used.
light_c_args = cc.get_supported_arguments(['-fno-math-errno', '-fno-trapping-math'])

# The kernels, once per instruction set (kernel_isa.c with LGL_ISA set);
# kernel.c picks one at run time.  -ffp-contract=off keeps every set's
# arithmetic the same (no FMA), so float and double agree bit for bit.
kernel_isa_flags = {
  'SSE2': [],
  'AVX2': ['-mavx2'],
  'AVX512': ['-mavx512f'],
}
# Under the sanitizers the kernels are compiled at -O1 (AddressSanitizer's
# own recommendation): the instrumented kernels of one set took 91 CPU-s
# at -O2 and 50 at -O1 (7 without sanitizers), the largest part of the
# sanitizer build.  The arithmetic is the same: no value-changing option.
kernel_sanitized_args = get_option('b_sanitize') == 'none' ? [] : ['-O1']
kernel_isa_libs = []
foreach isa, flags : kernel_isa_flags
  kernel_isa_libs += static_library('litgl_light_' + isa.to_lower(),
    files('kernel_isa.c'),
    c_args: light_c_args + flags + ['-DLGL_ISA=LGL_ISA_' + isa, '-ffp-contract=off'] + kernel_sanitized_args,
    pic: true)
endforeach

light_lib = static_library('litgl_light',
  files('env.c', 'geometry.c', 'reference.c', 'plan.c', 'kernel.c'),
  c_args: light_c_args,
  link_whole: kernel_isa_libs,
  dependencies: m_dep,
  pic: true)

light_dep = declare_dependency(link_with: light_lib,
  include_directories: include_directories('.'),
  dependencies: m_dep)
