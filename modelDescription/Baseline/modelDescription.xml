<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Baseline" guid="{bb19f2d8-9410-c9d4-f49a-3c5e4959c90d}" description="Trivial one-state FMU dx/dt = -k*x + u, solved exactly (benchmark baseline)" author="FlexGear project" version="0.1.0" copyright="FlexGear project" license="MIT" generationTool="flexgear build-fmu" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="Baseline" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="1" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusWarning" description="Warnings: the call succeeded but something needs attention"/>
    <Category name="logStatusDiscard" description="Why a call returned fmi2Discard (e.g. the integrator could not complete a step)"/>
    <Category name="logStatusError" description="Why a call returned fmi2Error (always logged)"/>
    <Category name="logStatusFatal" description="Why a call returned fmi2Fatal (always logged)"/>
    <Category name="logCalls" description="One line per FMI function call"/>
    <Category name="logAll" description="All of the above and every model category"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="20" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="x" valueReference="1" description="State x, decaying at rate k towards u/k" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="der(x)" valueReference="2" description="Time derivative of x, -k*x + u" causality="output" variability="continuous">
      <Real unit="1/s" derivative="1"/>
    </ScalarVariable>
    <ScalarVariable name="u" valueReference="3" description="Input u driving x" causality="input" variability="continuous">
      <Real unit="1/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="k" valueReference="4" description="Decay rate k (&gt; 0); may change between steps" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1/s" min="0" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="x0" valueReference="5" description="Initial value of x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="1"/>
      <Unknown index="2"/>
    </Outputs>
    <Derivatives>
      <Unknown index="2"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="1"/>
      <Unknown index="2"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
