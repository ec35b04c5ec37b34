// The ELF seeds of tests/fuzz/plugin_file/: the smallest shared libraries that dlopen
// loads, with no code to run. Built so (tests/fuzz/README.md):
//   gcc -shared -fPIC -nostdlib -s -Wl,--build-id=none -Wl,-z,noseparate-code \
//       plugin_file_seeds.c -o not_a_plugin.so
//   gcc ... -DVN_SEED_ABI=999 -o abi_999.so
// not_a_plugin.so exports nothing of a plugin; abi_999.so exports the two symbols that
// VN_PLUGIN does, claiming plugin API 999, so load_plugin goes one check further.
#ifdef VN_SEED_ABI
static const int abi = VN_SEED_ABI;
static const char descriptor[64];
// BOOST_DLL_ALIAS exports a pointer to the object under the alias's name.
__attribute__((visibility("default"))) const void* const vn_plugin_abi_version = &abi;
__attribute__((visibility("default"))) const void* const vn_plugin_descriptor = descriptor;
#else
__attribute__((visibility("default"))) int vn_seed_value = 1;
#endif
