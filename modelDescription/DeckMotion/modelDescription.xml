<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="DeckMotion" guid="{b387000c-a977-60c7-e560-2e9af155120e}" description="Helideck landing-spot motion of a frigate-like ship in a regular or irregular sea (body axes x forward, y starboard, z down; roll &gt; 0 starboard down, pitch &gt; 0 bow up, heave &gt; 0 down; FlexGear.deck.roll = -DeckMotion.roll)" author="FlexGear project" version="0.1.0" copyright="FlexGear project" license="MIT" generationTool="flexgear build-fmu" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="DeckMotion" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="1" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
      <DisplayUnit name="deg/s2" factor="57.29577951308232"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
      <DisplayUnit name="kn" factor="1.9438444924406046"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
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
  <DefaultExperiment startTime="0" stopTime="600" stepSize="0.05"/>
  <ModelVariables>
    <ScalarVariable name="roll" valueReference="1" description="Ship roll at the landing spot, &gt; 0 starboard down (body axes x forward, y starboard, z down); FlexGear.deck.roll = -roll" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="rollRate" valueReference="2" description="Time derivative of roll (exact), &gt; 0 rolling to starboard" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="rollAcceleration" valueReference="3" description="Second time derivative of roll (exact)" causality="output" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="pitch" valueReference="4" description="Ship pitch at the landing spot, &gt; 0 bow up" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="pitchRate" valueReference="5" description="Time derivative of pitch (exact)" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="pitchAcceleration" valueReference="6" description="Second time derivative of pitch (exact)" causality="output" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="heave" valueReference="7" description="Vertical displacement of the landing spot, &gt; 0 down (ship heave plus roll and pitch times the lever arm)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="heaveRate" valueReference="8" description="Time derivative of heave (exact), &gt; 0 moving down" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="heaveAcceleration" valueReference="9" description="Second time derivative of heave (exact), &gt; 0 down" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="sway" valueReference="10" description="Transverse displacement of the landing spot, &gt; 0 to starboard" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="swayRate" valueReference="11" description="Time derivative of sway (exact)" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="swayAcceleration" valueReference="12" description="Second time derivative of sway (exact)" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="waveElevation" valueReference="13" description="Undisturbed wave elevation at the ship&apos;s reference point, &gt; 0 up" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="rollNaturalPeriod" valueReference="20" description="IMO roll period 2 C B / sqrt(GM), C = 0.373 + 0.023 B/T - 0.043 L/100" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="sea.significantWaveHeight" valueReference="21" description="Significant wave height in use: significantWaveHeight, or the seaState&apos;s if that is 0" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="sea.peakPeriod" valueReference="22" description="Peak period in use: peakPeriod, or the seaState&apos;s if that is 0" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="seed" valueReference="100" description="Seed of the ChaCha8 generator of wave phases, frequencies and directions: the same seed gives the same sea on every machine" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="seaState" valueReference="101" description="Sea state (Bales 1983 North Atlantic, 2..8) giving Hs and Tp where significantWaveHeight or peakPeriod is 0" causality="parameter" variability="fixed" initial="exact">
      <Integer min="2" max="8" start="6"/>
    </ScalarVariable>
    <ScalarVariable name="significantWaveHeight" valueReference="102" description="Significant wave height Hs (regular sea: wave height); 0 = from seaState" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="peakPeriod" valueReference="103" description="Spectral peak period Tp (regular sea: wave period); 0 = from seaState" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="spectrum" valueReference="104" description="Wave spectrum: 1 Bretschneider/ITTC, 2 JONSWAP (gamma 3.3), 3 one regular wave of height Hs and period Tp along heading" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="3" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="spreading" valueReference="105" description="Directional spreading of an irregular sea about heading: 1 long-crested (every wave along heading), 2 cos^2 short-crested" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="2" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="waveComponents" valueReference="106" description="Number of random-phase wave components of an irregular sea" causality="parameter" variability="fixed" initial="exact">
      <Integer min="150" max="300" start="200"/>
    </ScalarVariable>
    <ScalarVariable name="timeOffset" valueReference="107" description="Added to the simulation time before the sea is evaluated: picks a window of the same sea" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="heading" valueReference="108" description="Main direction the waves travel relative to the bow: 180 deg head seas, 90 deg waves from port, 0 following (in [-2 pi, 2 pi]: both the 0..360 and the -180..180 deg conventions)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="2.6179938779914944"/>
    </ScalarVariable>
    <ScalarVariable name="speed" valueReference="109" description="Ship speed through the water" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" displayUnit="kn" min="0" start="7.716666666666667"/>
    </ScalarVariable>
    <ScalarVariable name="ship.length" valueReference="110" description="Waterline length L" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="132"/>
    </ScalarVariable>
    <ScalarVariable name="ship.beam" valueReference="111" description="Beam B" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="17.4"/>
    </ScalarVariable>
    <ScalarVariable name="ship.draft" valueReference="112" description="Draught T" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="5"/>
    </ScalarVariable>
    <ScalarVariable name="ship.metacentricHeight" valueReference="113" description="Transverse metacentric height GM" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="1.2"/>
    </ScalarVariable>
    <ScalarVariable name="ship.blockCoefficient" valueReference="114" description="Block coefficient Cb in (0, 1]: the heave/pitch closed forms use a box of breadth Cb*B (1: docs/DECK.md&apos;s box; an F124 is about 0.49)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="ship.rollDampingRatio" valueReference="115" description="Roll damping ratio in (0, 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.08"/>
    </ScalarVariable>
    <ScalarVariable name="ship.effectiveSlopeCoefficient" valueReference="116" description="Fraction of the wave slope that drives roll (&gt;= 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.75"/>
    </ScalarVariable>
    <ScalarVariable name="spot.x" valueReference="117" description="Landing spot forward of the reference point (amidships, waterline); |spot.x| &lt;= ship.length/2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="-55"/>
    </ScalarVariable>
    <ScalarVariable name="spot.y" valueReference="118" description="Landing spot to starboard of the centreline; |spot.y| &lt;= ship.beam/2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="spot.z" valueReference="119" description="Landing spot below the waterline (negative: above)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="-5"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="1"/>
      <Unknown index="2"/>
      <Unknown index="3"/>
      <Unknown index="4"/>
      <Unknown index="5"/>
      <Unknown index="6"/>
      <Unknown index="7"/>
      <Unknown index="8"/>
      <Unknown index="9"/>
      <Unknown index="10"/>
      <Unknown index="11"/>
      <Unknown index="12"/>
      <Unknown index="13"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="1"/>
      <Unknown index="2"/>
      <Unknown index="3"/>
      <Unknown index="4"/>
      <Unknown index="5"/>
      <Unknown index="6"/>
      <Unknown index="7"/>
      <Unknown index="8"/>
      <Unknown index="9"/>
      <Unknown index="10"/>
      <Unknown index="11"/>
      <Unknown index="12"/>
      <Unknown index="13"/>
      <Unknown index="14"/>
      <Unknown index="15"/>
      <Unknown index="16"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
