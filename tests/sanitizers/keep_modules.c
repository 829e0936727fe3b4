/* Linked into every target of a sanitized build (SNELL_SANITIZE) only.
 * The Vulkan loader dlclose()s the driver and the validation layer when the
 * instance is destroyed; LeakSanitizer reports at exit, by which time their
 * allocation stacks point into unmapped code ("<unknown module>"), so the
 * suppressions in lsan.supp, which name those modules, cannot match. Keeping
 * every module loaded makes each leak name its module. Nothing else changes:
 * a module unloaded at exit is unloaded by the process ending anyway. */
int dlclose(void* handle) {
  (void)handle;
  return 0;
}
