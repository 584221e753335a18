// ASan defaults for fastdds_subscriber only (the Fast DDS interop peer), linked into it by
// tests/sanitizers/CMakeLists.txt in the sanitizer build. Debian's libfastrtps 2.9 deletes
// its own StatisticsReaderImpl with a size that does not match its allocation (both inside
// libfastrtps.so, in DomainParticipant::delete_contained_entities at shutdown): a Fast DDS
// bug, reported by the sized-delete interceptor of our executable. ASan suppression files
// cannot name this check, so this one binary turns only it off; everything else stays on.
extern "C" const char* __asan_default_options() {
  return "new_delete_type_mismatch=0";
}
