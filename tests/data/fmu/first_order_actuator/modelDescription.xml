<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="FirstOrderActuator"
  guid="{6f1d2c4e-7a0b-4c1e-9d55-3b8e2a1f0c77}"
  description="Test brake actuator in C: first-order lag from motor current to clamp force (gear_plugin tests)"
  generationTool="hand-written"
  variableNamingConvention="flat"
  numberOfEventIndicators="0">

  <CoSimulation
    modelIdentifier="FirstOrderActuator"
    canHandleVariableCommunicationStepSize="true"
    canBeInstantiatedOnlyOncePerProcess="false"
    canNotUseMemoryManagementFunctions="true">
    <SourceFiles>
      <File name="first_order_actuator.c"/>
    </SourceFiles>
  </CoSimulation>

  <UnitDefinitions>
    <Unit name="A"><BaseUnit A="1"/></Unit>
    <Unit name="kN"><BaseUnit kg="1" m="1" s="-2" factor="1000"/></Unit>
    <Unit name="kN/A"><BaseUnit kg="1" m="1" s="-2" A="-1" factor="1000"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
  </UnitDefinitions>

  <DefaultExperiment startTime="0" stopTime="1" stepSize="0.005"/>

  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="current" valueReference="0" causality="input" variability="continuous"
                    description="motor current command">
      <Real unit="A" start="0"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="force" valueReference="1" causality="output" variability="continuous"
                    initial="exact" description="clamp force on the brake stack">
      <Real unit="kN" start="0"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="gain" valueReference="2" causality="parameter" variability="fixed"
                    initial="exact" description="steady clamp force per ampere">
      <Real unit="kN/A" start="6.0" min="0"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="time_constant" valueReference="3" causality="parameter" variability="fixed"
                    initial="exact" description="first-order time constant">
      <Real unit="s" start="0.05" min="1e-6"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="max_current" valueReference="4" causality="parameter" variability="fixed"
                    initial="exact" description="rated current; the command is clipped to [0, max_current]">
      <Real unit="A" start="12.0" min="0"/>
    </ScalarVariable>
  </ModelVariables>

  <ModelStructure>
    <Outputs>
      <Unknown index="2" dependencies=""/>
    </Outputs>
  </ModelStructure>

</fmiModelDescription>
