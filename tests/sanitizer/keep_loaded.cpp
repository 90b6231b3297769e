// A dlclose that unloads nothing, LD_PRELOADed by scripts/sanitize.sh into the editor's window
// tests under AddressSanitizer. GLX dlopens Mesa's driver (swrast_dri.so) for the window and
// unloads it before exit; the blocks the driver still holds (its driconf strings) then look
// leaked, from an "unknown module" that no suppression can name. With the driver kept mapped
// they stay reachable from its data, and LeakSanitizer checks everything else as usual.
// Test tooling only: never linked into mbm.
extern "C" int dlclose(void* handle) {
  (void)handle;
  return 0;
}
