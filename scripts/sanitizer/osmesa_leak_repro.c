/* LeakSanitizer proof for scripts/sanitizer/lsan.supp: Mesa's OSMesa leaks per context
   even when unbound and destroyed as documented (see that file for the command). */
/* One OSMesa GL 3.3 core context: create, make current, unbind, destroy. Nothing else. */
#include <GL/osmesa.h>
#include <stdlib.h>
int main(void) {
    const int attributes[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_STENCIL_BITS, 0,
                              OSMESA_ACCUM_BITS, 0, OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                              OSMESA_CONTEXT_MAJOR_VERSION, 3, OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
    for (int i = 0; i < (getenv("N") ? atoi(getenv("N")) : 1); ++i) {
        OSMesaContext ctx = OSMesaCreateContextAttribs(attributes, NULL);
        if (!ctx) return 1;
        unsigned char* buf = calloc(64 * 64 * 4, 1);
        if (!OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, 64, 64)) return 2;
        OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
        OSMesaDestroyContext(ctx);
        free(buf);
    }
    return 0;
}
