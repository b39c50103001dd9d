// Built into the command-line program in a sanitizer build only
// (-DFORCEDIST_SANITIZE=ON): LeakSanitizer's suppressions for what third-party
// libraries leak. Debian's libfastrtps 2.9 security plugins (PKIDH's
// handshakes, FileProvider::load_ca) keep OpenSSL objects they never free,
// ~17 kB per secured participant of `forcedist serve`; their stacks end in
// libcrypto, which has no frame pointers, so the library is what is matched.
// (forcedist itself does not call OpenSSL.)
extern "C" const char* __lsan_default_suppressions();
extern "C" const char* __lsan_default_suppressions() { return "leak:libcrypto.so\n"; }
