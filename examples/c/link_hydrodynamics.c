/* Calls LinkHydrodynamics from C, linked (not dlopened) against libLinkHydrodynamics.so
 * through the <modelIdentifier>_-prefixed entry points: link 1 of the left arm at rest,
 * pointing straight down (phi = pi), in a uniform 0.3 m/s current along +Y, no gust.
 *
 *   cc -Iinclude examples/c/link_hydrodynamics.c -Ltarget/release -lLinkHydrodynamics \
 *      -Wl,-rpath,target/release -o target/link_hydrodynamics && target/link_hydrodynamics
 *
 * Prints the wrench on that link (F_y, F_z, M_x, in %a hex float) and exits non-zero on any
 * FMI error.
 */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>

#include "LinkHydrodynamics.h"

static void logger(fmi2ComponentEnvironment env, fmi2String instance, fmi2Status status,
                   fmi2String category, fmi2String message, ...) {
    (void)env;
    va_list args;
    va_start(args, message);
    fprintf(stderr, "[%s|%s|%d] ", instance, category, (int)status);
    vfprintf(stderr, message, args);
    fputc('\n', stderr);
    va_end(args);
}

static void check(fmi2Status s, const char *what) {
    if (s != fmi2OK) {
        fprintf(stderr, "%s returned %d\n", what, (int)s);
        exit(1);
    }
}

int main(void) {
    fmi2CallbackFunctions callbacks = {logger, calloc, free, NULL, NULL};
    fmi2Component c = LinkHydrodynamics_fmi2Instantiate("c-example", fmi2CoSimulation, LinkHydrodynamics_GUID, NULL,
                                                        &callbacks, fmi2False, fmi2False);
    if (!c) return 1;
    check(LinkHydrodynamics_fmi2SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2True, 1.0), "setup");
    check(LinkHydrodynamics_fmi2EnterInitializationMode(c), "enter");
    const fmi2ValueReference gust = LinkHydrodynamics_VR_gust_speed;
    const fmi2Real no_gust = 0.0;
    check(LinkHydrodynamics_fmi2SetReal(c, &gust, 1, &no_gust), "set gust.speed");
    check(LinkHydrodynamics_fmi2ExitInitializationMode(c), "exit");

    const fmi2ValueReference in[3] = {LinkHydrodynamics_VR_arm_left_link_1__phi, LinkHydrodynamics_VR_water_current_v_y,
                                      LinkHydrodynamics_VR_arm_left_link_1__z};
    const fmi2Real values[3] = {3.14159265358979323846, 0.3, -0.35};
    check(LinkHydrodynamics_fmi2SetReal(c, in, 3, values), "set inputs");
    check(LinkHydrodynamics_fmi2DoStep(c, 0.0, 1e-3, fmi2True), "step");
    const fmi2ValueReference out[3] = {LinkHydrodynamics_VR_arm_left_link_1__wrench_F_y, LinkHydrodynamics_VR_arm_left_link_1__wrench_F_z,
                                       LinkHydrodynamics_VR_arm_left_link_1__wrench_M_x};
    fmi2Real w[3];
    check(LinkHydrodynamics_fmi2GetReal(c, out, 3, w), "get wrench");
    printf("%a %a %a\n", w[0], w[1], w[2]);
    check(LinkHydrodynamics_fmi2Terminate(c), "terminate");
    LinkHydrodynamics_fmi2FreeInstance(c);
    return 0;
}
