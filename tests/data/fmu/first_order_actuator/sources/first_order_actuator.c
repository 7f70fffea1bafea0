/* FirstOrderActuator: a small brake actuator written in C against the FMI 2.0 headers
 * (co-simulation), for the gear_plugin FMI tests.
 *
 *   i_c   = clip(current, 0, max_current)                        [A]
 *   dF/dt = (gain * i_c - F) / time_constant                     [kN/s]
 *
 * integrated exactly over each communication step (the current is held over the step):
 *   F(t + h) = F_ss + (F(t) - F_ss) * exp(-h / time_constant),   F_ss = gain * i_c.
 *
 * Value references: 0 current (input, A), 1 force (output, kN),
 *                   2 gain (kN/A), 3 time_constant (s), 4 max_current (A) (fixed parameters).
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "fmi2Functions.h"

#define GUID "{6f1d2c4e-7a0b-4c1e-9d55-3b8e2a1f0c77}"
#define N_REALS 5

enum { VR_CURRENT, VR_FORCE, VR_GAIN, VR_TIME_CONSTANT, VR_MAX_CURRENT };

typedef enum { S_INSTANTIATED, S_INITIALIZATION, S_STEP, S_TERMINATED } Phase;

typedef struct {
    fmi2Real r[N_REALS];
    fmi2Real time;
    Phase phase;
    fmi2CallbackFunctions cb;
    char *name;
} Instance;

static void set_defaults(Instance *m) {
    m->r[VR_CURRENT] = 0.0;
    m->r[VR_FORCE] = 0.0;
    m->r[VR_GAIN] = 6.0;
    m->r[VR_TIME_CONSTANT] = 0.05;
    m->r[VR_MAX_CURRENT] = 12.0;
    m->time = 0.0;
    m->phase = S_INSTANTIATED;
}

static void log_error(Instance *m, const char *message) {
    if (m && m->cb.logger) {
        m->cb.logger(m->cb.componentEnvironment, m->name, fmi2Error, "logStatusError", message);
    }
}

/* ---- common functions ---------------------------------------------------------------------- */

const char *fmi2GetTypesPlatform(void) { return fmi2TypesPlatform; }

const char *fmi2GetVersion(void) { return fmi2Version; }

fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean loggingOn, size_t nCategories,
                               const fmi2String categories[]) {
    (void)c; (void)loggingOn; (void)nCategories; (void)categories;
    return fmi2OK;
}

fmi2Component fmi2Instantiate(fmi2String instanceName, fmi2Type fmuType, fmi2String fmuGUID,
                              fmi2String fmuResourceLocation, const fmi2CallbackFunctions *functions,
                              fmi2Boolean visible, fmi2Boolean loggingOn) {
    Instance *m;
    (void)fmuResourceLocation; (void)visible; (void)loggingOn;
    if (fmuType != fmi2CoSimulation || fmuGUID == NULL || strcmp(fmuGUID, GUID) != 0) {
        return NULL;
    }
    m = (Instance *)calloc(1, sizeof(Instance));
    if (m == NULL) {
        return NULL;
    }
    if (functions != NULL) {
        m->cb = *functions;
    }
    m->name = (char *)malloc(strlen(instanceName ? instanceName : "") + 1);
    if (m->name == NULL) {
        free(m);
        return NULL;
    }
    strcpy(m->name, instanceName ? instanceName : "");
    set_defaults(m);
    return m;
}

void fmi2FreeInstance(fmi2Component c) {
    Instance *m = (Instance *)c;
    if (m) {
        free(m->name);
        free(m);
    }
}

fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean toleranceDefined, fmi2Real tolerance,
                               fmi2Real startTime, fmi2Boolean stopTimeDefined, fmi2Real stopTime) {
    Instance *m = (Instance *)c;
    (void)toleranceDefined; (void)tolerance; (void)stopTimeDefined; (void)stopTime;
    m->time = startTime;
    return fmi2OK;
}

fmi2Status fmi2EnterInitializationMode(fmi2Component c) {
    ((Instance *)c)->phase = S_INITIALIZATION;
    return fmi2OK;
}

fmi2Status fmi2ExitInitializationMode(fmi2Component c) {
    Instance *m = (Instance *)c;
    if (!(m->r[VR_TIME_CONSTANT] > 0.0) || m->r[VR_GAIN] < 0.0 || m->r[VR_MAX_CURRENT] < 0.0) {
        log_error(m, "parameters out of range: need time_constant > 0, gain >= 0, max_current >= 0");
        return fmi2Error;
    }
    m->phase = S_STEP;
    return fmi2OK;
}

fmi2Status fmi2Terminate(fmi2Component c) {
    ((Instance *)c)->phase = S_TERMINATED;
    return fmi2OK;
}

fmi2Status fmi2Reset(fmi2Component c) {
    set_defaults((Instance *)c);
    return fmi2OK;
}

/* ---- values -------------------------------------------------------------------------------- */

fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Real value[]) {
    Instance *m = (Instance *)c;
    size_t k;
    for (k = 0; k < nvr; k++) {
        if (vr[k] >= N_REALS) {
            log_error(m, "fmi2GetReal: unknown value reference");
            return fmi2Error;
        }
        value[k] = m->r[vr[k]];
    }
    return fmi2OK;
}

fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2Real value[]) {
    Instance *m = (Instance *)c;
    size_t k;
    for (k = 0; k < nvr; k++) {
        if (vr[k] >= N_REALS || vr[k] == VR_FORCE) {
            log_error(m, "fmi2SetReal: value reference is not settable");
            return fmi2Error;
        }
        if (vr[k] != VR_CURRENT && m->phase == S_STEP) {
            log_error(m, "fmi2SetReal: fixed parameters cannot change after initialization");
            return fmi2Error;
        }
        m->r[vr[k]] = value[k];
    }
    return fmi2OK;
}

fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Integer value[]) {
    (void)c; (void)vr; (void)value;
    return nvr == 0 ? fmi2OK : fmi2Error;
}

fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Boolean value[]) {
    (void)c; (void)vr; (void)value;
    return nvr == 0 ? fmi2OK : fmi2Error;
}

fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2String value[]) {
    (void)c; (void)vr; (void)value;
    return nvr == 0 ? fmi2OK : fmi2Error;
}

fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2Integer value[]) {
    (void)c; (void)vr; (void)value;
    return nvr == 0 ? fmi2OK : fmi2Error;
}

fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2Boolean value[]) {
    (void)c; (void)vr; (void)value;
    return nvr == 0 ? fmi2OK : fmi2Error;
}

fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2String value[]) {
    (void)c; (void)vr; (void)value;
    return nvr == 0 ? fmi2OK : fmi2Error;
}

/* ---- optional capabilities (not supported) ------------------------------------------------- */

fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate *FMUstate) {
    (void)c; (void)FMUstate;
    return fmi2Error;
}

fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate FMUstate) {
    (void)c; (void)FMUstate;
    return fmi2Error;
}

fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate *FMUstate) {
    (void)c; (void)FMUstate;
    return fmi2Error;
}

fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate FMUstate, size_t *size) {
    (void)c; (void)FMUstate; (void)size;
    return fmi2Error;
}

fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate FMUstate, fmi2Byte serializedState[], size_t size) {
    (void)c; (void)FMUstate; (void)serializedState; (void)size;
    return fmi2Error;
}

fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte serializedState[], size_t size,
                                   fmi2FMUstate *FMUstate) {
    (void)c; (void)serializedState; (void)size; (void)FMUstate;
    return fmi2Error;
}

fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference vUnknown_ref[], size_t nUnknown,
                                        const fmi2ValueReference vKnown_ref[], size_t nKnown,
                                        const fmi2Real dvKnown[], fmi2Real dvUnknown[]) {
    (void)c; (void)vUnknown_ref; (void)nUnknown; (void)vKnown_ref; (void)nKnown; (void)dvKnown; (void)dvUnknown;
    return fmi2Error;
}

/* ---- co-simulation ------------------------------------------------------------------------- */

fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                       const fmi2Integer order[], const fmi2Real value[]) {
    (void)c; (void)vr; (void)nvr; (void)order; (void)value;
    return fmi2Error;
}

fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                        const fmi2Integer order[], fmi2Real value[]) {
    (void)c; (void)vr; (void)nvr; (void)order; (void)value;
    return fmi2Error;
}

fmi2Status fmi2DoStep(fmi2Component c, fmi2Real currentCommunicationPoint, fmi2Real communicationStepSize,
                      fmi2Boolean noSetFMUStatePriorToCurrentPoint) {
    Instance *m = (Instance *)c;
    fmi2Real i, f_ss;
    (void)noSetFMUStatePriorToCurrentPoint;
    if (m->phase != S_STEP || communicationStepSize < 0.0) {
        log_error(m, "fmi2DoStep: not initialized, or negative step size");
        return fmi2Error;
    }
    i = m->r[VR_CURRENT];
    if (i < 0.0) i = 0.0;
    if (i > m->r[VR_MAX_CURRENT]) i = m->r[VR_MAX_CURRENT];
    f_ss = m->r[VR_GAIN] * i;
    m->r[VR_FORCE] = f_ss + (m->r[VR_FORCE] - f_ss) * exp(-communicationStepSize / m->r[VR_TIME_CONSTANT]);
    m->time = currentCommunicationPoint + communicationStepSize;
    return fmi2OK;
}

fmi2Status fmi2CancelStep(fmi2Component c) {
    (void)c;
    return fmi2Error;
}

fmi2Status fmi2GetStatus(fmi2Component c, const fmi2StatusKind s, fmi2Status *value) {
    (void)c; (void)s; (void)value;
    return fmi2Discard;
}

fmi2Status fmi2GetRealStatus(fmi2Component c, const fmi2StatusKind s, fmi2Real *value) {
    Instance *m = (Instance *)c;
    if (s == fmi2LastSuccessfulTime) {
        *value = m->time;
        return fmi2OK;
    }
    return fmi2Discard;
}

fmi2Status fmi2GetIntegerStatus(fmi2Component c, const fmi2StatusKind s, fmi2Integer *value) {
    (void)c; (void)s; (void)value;
    return fmi2Discard;
}

fmi2Status fmi2GetBooleanStatus(fmi2Component c, const fmi2StatusKind s, fmi2Boolean *value) {
    (void)c; (void)s; (void)value;
    return fmi2Discard;
}

fmi2Status fmi2GetStringStatus(fmi2Component c, const fmi2StatusKind s, fmi2String *value) {
    (void)c; (void)s; (void)value;
    return fmi2Discard;
}
