<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="PassiveFoundation" guid="{74006b49-fc0e-5de2-b178-5e0142f01e14}" description="One-DOF impedance-controlled manipulator on a passive foundation against a stiff environment (Sec. 5.1)" version="0.1.0" generationTool="hydroarm 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="PassiveFoundation" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="J">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="W">
      <BaseUnit kg="1" m="2" s="-3"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusWarning" description="Messages of calls that return fmi2Warning"/>
    <Category name="logStatusDiscard" description="Messages of calls that return fmi2Discard (always emitted)"/>
    <Category name="logStatusError" description="Messages of calls that return fmi2Error (always emitted)"/>
    <Category name="logStatusFatal" description="Messages of calls that return fmi2Fatal (always emitted)"/>
    <Category name="logCalls" description="Every FMI function call with its arguments"/>
    <Category name="logModel" description="Diagnostics of the model's own computations"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="5" tolerance="0.000000001" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="base.M_b" valueReference="0" description="Base mass M_b (Fig. 2)" causality="parameter" variability="fixed">
      <Real unit="kg" start="30.0"/>
    </ScalarVariable>
    <ScalarVariable name="foundation.M_p" valueReference="1" description="Passive foundation mass M_p (Fig. 3)" causality="parameter" variability="fixed">
      <Real unit="kg" start="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="foundation.K_p" valueReference="2" description="Passive foundation stiffness K_p" causality="parameter" variability="fixed">
      <Real unit="N/m" start="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="foundation.R_p" valueReference="3" description="Passive foundation damping R_p" causality="parameter" variability="fixed">
      <Real unit="N.s/m" start="500.0"/>
    </ScalarVariable>
    <ScalarVariable name="link.m_p" valueReference="4" description="Lumped link mass m_p" causality="parameter" variability="fixed">
      <Real unit="kg" start="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="impedance.K_d" valueReference="5" description="Impedance stiffness between reference and link" causality="parameter" variability="tunable">
      <Real unit="N/m" start="2000.0"/>
    </ScalarVariable>
    <ScalarVariable name="impedance.B_d" valueReference="6" description="Impedance damping between reference and link" causality="parameter" variability="tunable">
      <Real unit="N.s/m" start="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="reference.a" valueReference="7" description="Amplitude a of the half-rectified sinusoidal velocity, Eq. (20)" causality="parameter" variability="fixed">
      <Real unit="m" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="reference.omega" valueReference="8" description="Angular frequency of Eq. (20) (the paper's pi/2)" causality="parameter" variability="fixed">
      <Real unit="rad/s" start="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="environment.Z_w" valueReference="9" description="Environment boundary position Z_w, Eq. (21)" causality="parameter" variability="fixed">
      <Real unit="m" start="0.035"/>
    </ScalarVariable>
    <ScalarVariable name="environment.K_e" valueReference="10" description="Environment stiffness K_e, Eq. (21)" causality="parameter" variability="fixed">
      <Real unit="N/m" start="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="environment.R_e" valueReference="11" description="Environment damping (only while in contact, never pulls)" causality="parameter" variability="fixed">
      <Real unit="N.s/m" start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="base.z_start" valueReference="12" description="Initial base displacement from the foundation's rest position" causality="parameter" variability="fixed">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="base.v_start" valueReference="13" description="Initial base velocity" causality="parameter" variability="fixed">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="link.l_start" valueReference="14" description="Initial actuator extension (also the reference's start)" causality="parameter" variability="fixed">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="solver.rtol" valueReference="15" description="Relative tolerance of the internal Dormand-Prince 5(4) integrator" causality="parameter" variability="fixed">
      <Real unit="1" start="1e-9"/>
    </ScalarVariable>
    <ScalarVariable name="solver.atol" valueReference="16" description="Absolute tolerance of the internal integrator" causality="parameter" variability="fixed">
      <Real unit="1" start="1e-12"/>
    </ScalarVariable>
    <ScalarVariable name="solver.h_max" valueReference="17" description="Largest internal integration step" causality="parameter" variability="fixed">
      <Real unit="s" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="base.F_dist" valueReference="18" description="External force on the base along z (held over each step)" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="base.z" valueReference="19" description="Base position z_b" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="base.v" valueReference="20" description="Base velocity" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="tip.Q_tip" valueReference="21" description="Tip position Q_tip" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tip.v" valueReference="22" description="Tip velocity" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="link.l" valueReference="23" description="Actuator extension l = Q_tip - z_b, as the controller measures it" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="reference.z" valueReference="24" description="Reference extension (integral of Eq. 20)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="reference.v" valueReference="25" description="Reference velocity F_vref of Eq. (20)" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="actuator.F" valueReference="26" description="Impedance actuator force on the link" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="environment.e_env" valueReference="27" description="Environment effort e_env of Eq. (21)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="environment.contact" valueReference="28" description="True while the tip is beyond Z_w" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="power.actuator" valueReference="29" description="Power delivered by the actuator port" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="power.foundation_spring" valueReference="30" description="Power into the foundation spring K_p" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="power.foundation_damper" valueReference="31" description="Power dissipated by the foundation damper R_p" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="power.environment" valueReference="32" description="Power into the environment port" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="power.disturbance" valueReference="33" description="Power delivered by the external force base.F_dist" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="energy.kinetic" valueReference="34" description="Kinetic energy of base, foundation and link" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="energy.foundation_spring" valueReference="35" description="Energy stored in the foundation spring" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="energy.environment_spring" valueReference="36" description="Energy stored in the environment spring" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="work.actuator" valueReference="37" description="Cumulative actuator work" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="work.disturbance" valueReference="38" description="Cumulative work of the external force" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="work.foundation_damper" valueReference="39" description="Cumulative energy dissipated by the foundation damper" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="work.environment_damper" valueReference="40" description="Cumulative energy dissipated by the environment damper" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="energy.balance_residual" valueReference="41" description="Stored energy change minus net work (zero up to solver error)" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="20" dependencies=""/>
      <Unknown index="21" dependencies=""/>
      <Unknown index="22" dependencies=""/>
      <Unknown index="23" dependencies=""/>
      <Unknown index="24" dependencies=""/>
      <Unknown index="25" dependencies=""/>
      <Unknown index="26" dependencies=""/>
      <Unknown index="27" dependencies=""/>
      <Unknown index="28" dependencies=""/>
      <Unknown index="29" dependencies=""/>
      <Unknown index="30" dependencies=""/>
      <Unknown index="31" dependencies=""/>
      <Unknown index="32" dependencies=""/>
      <Unknown index="33" dependencies=""/>
      <Unknown index="34" dependencies="19"/>
      <Unknown index="35" dependencies=""/>
      <Unknown index="36" dependencies=""/>
      <Unknown index="37" dependencies=""/>
      <Unknown index="38" dependencies=""/>
      <Unknown index="39" dependencies=""/>
      <Unknown index="40" dependencies=""/>
      <Unknown index="41" dependencies=""/>
      <Unknown index="42" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="20" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18"/>
      <Unknown index="21" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18"/>
      <Unknown index="22" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18"/>
      <Unknown index="23" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18"/>
      <Unknown index="24" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18"/>
      <Unknown index="25" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18"/>
      <Unknown index="26" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18"/>
      <Unknown index="27" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18"/>
      <Unknown index="28" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18"/>
      <Unknown index="29" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18"/>
      <Unknown index="30" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18"/>
      <Unknown index="31" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18"/>
      <Unknown index="32" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18"/>
      <Unknown index="33" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18"/>
      <Unknown index="34" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19"/>
      <Unknown index="35" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18"/>
      <Unknown index="36" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18"/>
      <Unknown index="37" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18"/>
      <Unknown index="38" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18"/>
      <Unknown index="39" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18"/>
      <Unknown index="40" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18"/>
      <Unknown index="41" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18"/>
      <Unknown index="42" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
