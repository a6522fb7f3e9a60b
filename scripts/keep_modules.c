/* Preloaded by scripts/sanitize.sh: dlclose() that keeps the library loaded.
 * libglvnd unloads Mesa's GLX driver (libGLX_mesa, swrast_dri) when a GLFW window's display
 * closes. Blocks the driver still holds then lose the globals that pointed at them and their
 * allocation stacks lose their module names, so LeakSanitizer reports them as leaks it can
 * neither see through nor match against lsan_mesa.supp. Keeping every module mapped until
 * exit lets LeakSanitizer judge them like any other allocation. */
int dlclose(void *handle) {
  (void)handle;
  return 0;
}
