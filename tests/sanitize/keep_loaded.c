/* Preloaded into the AddressSanitizer test run (scripts/sanitize.sh): dlclose() keeps libraries
 * loaded. Mesa unloads its driver on the last context's destruction; LeakSanitizer then sees the
 * driver's global allocations as leaks of an unmapped module that no suppression can name. With
 * the driver kept, they stay reachable and real leaks stay visible. */
int dlclose(void* handle) {
    (void)handle;
    return 0;
}
