// The FMI 2.0 co-simulation functions of Paynter's FMU runtime: each checks its arguments
// and hands over to fmu::Instance. Only these symbols leave the shared library (fmu/CMakeLists.txt).
#include "fmu/fmi2_api.h"
#include "fmu/fmu_instance.h"

#include <cstring>

#define PAYNTER_FMI2_EXPORT extern "C" __attribute__((visibility("default")))

namespace {

using paynter::fmu::Instance;

struct Component {
    std::unique_ptr<Instance> instance;
    QByteArray name;
    fmi2CallbackFunctions callbacks;
    bool logging = false;
    double lastSuccessfulTime = 0.0;
};

fmi2Status toFmi(Instance::Status s)
{
    switch (s) {
    case Instance::Status::Ok:
        return fmi2OK;
    case Instance::Status::Warning:
        return fmi2Warning;
    case Instance::Status::Discard:
        return fmi2Discard;
    case Instance::Status::Error:
        return fmi2Error;
    case Instance::Status::Fatal:
        return fmi2Fatal;
    }
    return fmi2Error;
}

Component* component(fmi2Component c)
{
    return static_cast<Component*>(c);
}

fmi2Status unsupported(fmi2Component c, const char* what)
{
    Component* self = component(c);
    if (self && self->callbacks.logger)
        self->callbacks.logger(self->callbacks.componentEnvironment, self->name.constData(), fmi2Error,
            "logStatusError", "%s is not supported by Paynter's FMU (co-simulation with real variables only)",
            what);
    return fmi2Error;
}

} // namespace

PAYNTER_FMI2_EXPORT const char* fmi2GetTypesPlatform(void)
{
    return "default";
}
PAYNTER_FMI2_EXPORT const char* fmi2GetVersion(void)
{
    return "2.0";
}

PAYNTER_FMI2_EXPORT fmi2Status fmi2SetDebugLogging(
    fmi2Component c, fmi2Boolean loggingOn, size_t, const fmi2String[])
{
    if (!c)
        return fmi2Error;
    component(c)->logging = loggingOn != fmi2False;
    return fmi2OK;
}

PAYNTER_FMI2_EXPORT fmi2Component fmi2Instantiate(fmi2String instanceName, fmi2Type type, fmi2String guid,
    fmi2String resourceLocation, const fmi2CallbackFunctions* callbacks, fmi2Boolean, fmi2Boolean loggingOn)
{
    if (!callbacks || !callbacks->logger)
        return nullptr;
    const char* name = instanceName ? instanceName : "";
    if (type != fmi2CoSimulation) {
        callbacks->logger(callbacks->componentEnvironment, name, fmi2Error, "logStatusError",
            "this FMU supports co-simulation only");
        return nullptr;
    }
    if (!resourceLocation) {
        callbacks->logger(
            callbacks->componentEnvironment, name, fmi2Error, "logStatusError", "no resource location given");
        return nullptr;
    }
    auto* self = new Component { nullptr, QByteArray(name), *callbacks, loggingOn != fmi2False, 0.0 };
    auto logger = [self](Instance::Status status, const QString& category, const QString& message) {
        if (status == Instance::Status::Ok && !self->logging)
            return;
        self->callbacks.logger(self->callbacks.componentEnvironment, self->name.constData(), toFmi(status),
            category.toUtf8().constData(), "%s", message.toUtf8().constData());
    };
    self->instance = Instance::instantiate(
        QString::fromUtf8(resourceLocation), QString::fromUtf8(guid ? guid : ""), logger);
    if (!self->instance) {
        delete self;
        return nullptr;
    }
    return self;
}

PAYNTER_FMI2_EXPORT void fmi2FreeInstance(fmi2Component c)
{
    delete component(c);
}

PAYNTER_FMI2_EXPORT fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean toleranceDefined,
    fmi2Real tolerance, fmi2Real startTime, fmi2Boolean stopTimeDefined, fmi2Real stopTime)
{
    if (!c)
        return fmi2Error;
    const fmi2Status s = toFmi(component(c)->instance->setupExperiment(
        toleranceDefined != fmi2False, tolerance, startTime, stopTimeDefined != fmi2False, stopTime));
    component(c)->lastSuccessfulTime = startTime;
    return s;
}

PAYNTER_FMI2_EXPORT fmi2Status fmi2EnterInitializationMode(fmi2Component c)
{
    return c ? toFmi(component(c)->instance->enterInitialization()) : fmi2Error;
}

PAYNTER_FMI2_EXPORT fmi2Status fmi2ExitInitializationMode(fmi2Component c)
{
    return c ? toFmi(component(c)->instance->exitInitialization()) : fmi2Error;
}

PAYNTER_FMI2_EXPORT fmi2Status fmi2Terminate(fmi2Component c)
{
    return c ? toFmi(component(c)->instance->terminate()) : fmi2Error;
}
PAYNTER_FMI2_EXPORT fmi2Status fmi2Reset(fmi2Component c)
{
    return c ? toFmi(component(c)->instance->reset()) : fmi2Error;
}

PAYNTER_FMI2_EXPORT fmi2Status fmi2GetReal(
    fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Real value[])
{
    if (!c || (nvr > 0 && (!vr || !value)))
        return fmi2Error;
    for (size_t i = 0; i < nvr; ++i)
        if (const fmi2Status s = toFmi(component(c)->instance->getReal(vr[i], value[i])); s != fmi2OK)
            return s;
    return fmi2OK;
}

PAYNTER_FMI2_EXPORT fmi2Status fmi2SetReal(
    fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2Real value[])
{
    if (!c || (nvr > 0 && (!vr || !value)))
        return fmi2Error;
    for (size_t i = 0; i < nvr; ++i)
        if (const fmi2Status s = toFmi(component(c)->instance->setReal(vr[i], value[i])); s != fmi2OK)
            return s;
    return fmi2OK;
}

PAYNTER_FMI2_EXPORT fmi2Status fmi2GetInteger(
    fmi2Component c, const fmi2ValueReference[], size_t nvr, fmi2Integer[])
{
    return nvr == 0 ? fmi2OK : unsupported(c, "fmi2GetInteger");
}
PAYNTER_FMI2_EXPORT fmi2Status fmi2GetBoolean(
    fmi2Component c, const fmi2ValueReference[], size_t nvr, fmi2Boolean[])
{
    return nvr == 0 ? fmi2OK : unsupported(c, "fmi2GetBoolean");
}
PAYNTER_FMI2_EXPORT fmi2Status fmi2GetString(
    fmi2Component c, const fmi2ValueReference[], size_t nvr, fmi2String[])
{
    return nvr == 0 ? fmi2OK : unsupported(c, "fmi2GetString");
}
PAYNTER_FMI2_EXPORT fmi2Status fmi2SetInteger(
    fmi2Component c, const fmi2ValueReference[], size_t nvr, const fmi2Integer[])
{
    return nvr == 0 ? fmi2OK : unsupported(c, "fmi2SetInteger");
}
PAYNTER_FMI2_EXPORT fmi2Status fmi2SetBoolean(
    fmi2Component c, const fmi2ValueReference[], size_t nvr, const fmi2Boolean[])
{
    return nvr == 0 ? fmi2OK : unsupported(c, "fmi2SetBoolean");
}
PAYNTER_FMI2_EXPORT fmi2Status fmi2SetString(
    fmi2Component c, const fmi2ValueReference[], size_t nvr, const fmi2String[])
{
    return nvr == 0 ? fmi2OK : unsupported(c, "fmi2SetString");
}

PAYNTER_FMI2_EXPORT fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate*)
{
    return unsupported(c, "fmi2GetFMUstate");
}
PAYNTER_FMI2_EXPORT fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate)
{
    return unsupported(c, "fmi2SetFMUstate");
}
PAYNTER_FMI2_EXPORT fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate*)
{
    return unsupported(c, "fmi2FreeFMUstate");
}
PAYNTER_FMI2_EXPORT fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate, size_t*)
{
    return unsupported(c, "fmi2SerializedFMUstateSize");
}
PAYNTER_FMI2_EXPORT fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate, fmi2Byte[], size_t)
{
    return unsupported(c, "fmi2SerializeFMUstate");
}
PAYNTER_FMI2_EXPORT fmi2Status fmi2DeSerializeFMUstate(
    fmi2Component c, const fmi2Byte[], size_t, fmi2FMUstate*)
{
    return unsupported(c, "fmi2DeSerializeFMUstate");
}
PAYNTER_FMI2_EXPORT fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference[],
    size_t, const fmi2ValueReference[], size_t, const fmi2Real[], fmi2Real[])
{
    return unsupported(c, "fmi2GetDirectionalDerivative");
}
PAYNTER_FMI2_EXPORT fmi2Status fmi2SetRealInputDerivatives(
    fmi2Component c, const fmi2ValueReference[], size_t nvr, const fmi2Integer[], const fmi2Real[])
{
    return nvr == 0 ? fmi2OK : unsupported(c, "fmi2SetRealInputDerivatives");
}
PAYNTER_FMI2_EXPORT fmi2Status fmi2GetRealOutputDerivatives(
    fmi2Component c, const fmi2ValueReference[], size_t nvr, const fmi2Integer[], fmi2Real[])
{
    return nvr == 0 ? fmi2OK : unsupported(c, "fmi2GetRealOutputDerivatives");
}

PAYNTER_FMI2_EXPORT fmi2Status fmi2DoStep(
    fmi2Component c, fmi2Real currentCommunicationPoint, fmi2Real communicationStepSize, fmi2Boolean)
{
    if (!c)
        return fmi2Error;
    const fmi2Status s
        = toFmi(component(c)->instance->doStep(currentCommunicationPoint, communicationStepSize));
    if (s == fmi2OK)
        component(c)->lastSuccessfulTime = currentCommunicationPoint + communicationStepSize;
    return s;
}

PAYNTER_FMI2_EXPORT fmi2Status fmi2CancelStep(fmi2Component c)
{
    return unsupported(c, "fmi2CancelStep");
}

PAYNTER_FMI2_EXPORT fmi2Status fmi2GetStatus(fmi2Component c, const fmi2StatusKind, fmi2Status*)
{
    return unsupported(c, "fmi2GetStatus");
}

PAYNTER_FMI2_EXPORT fmi2Status fmi2GetRealStatus(fmi2Component c, const fmi2StatusKind kind, fmi2Real* value)
{
    if (!c || !value)
        return fmi2Error;
    if (kind != fmi2LastSuccessfulTime)
        return fmi2Discard;
    *value = component(c)->lastSuccessfulTime;
    return fmi2OK;
}

PAYNTER_FMI2_EXPORT fmi2Status fmi2GetIntegerStatus(fmi2Component c, const fmi2StatusKind, fmi2Integer*)
{
    return unsupported(c, "fmi2GetIntegerStatus");
}
PAYNTER_FMI2_EXPORT fmi2Status fmi2GetBooleanStatus(fmi2Component c, const fmi2StatusKind, fmi2Boolean* value)
{
    if (!c || !value)
        return fmi2Error;
    *value = fmi2False; // never terminated by the FMU itself
    return fmi2OK;
}
PAYNTER_FMI2_EXPORT fmi2Status fmi2GetStringStatus(fmi2Component c, const fmi2StatusKind, fmi2String*)
{
    return unsupported(c, "fmi2GetStringStatus");
}
