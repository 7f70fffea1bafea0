<?xml version="1.0"?>
<!--
  gp_controls - primary control channels of gp_a320 (no actuator dynamics: surfaces follow
  the commands instantly; the paper's runs use fixed deflections).

  Sign conventions (JSBSim): +elevator = trailing edge down (nose down),
  +aileron = right wing down roll, +rudder = trailing edge left (nose-left yaw; FlightGear
  sends minus the pedal).  Nose-wheel steering is JSBSim's own: steer angle =
  fcs/steer-cmd-norm * max_steer (75 deg, tiller authority; + = wheel turned right).

  Maximum deflections (A320 public data, FCOM-level figures; see docs/aircraft.md):
    rudder +-30 deg (gp/rudder-max-deg; the real limiter reduces it with speed - not modelled)
    elevator 30 deg trailing edge up / 17 deg trailing edge down
    aileron +-25 deg
-->
<system name="gp_controls">

  <property value="30"> gp/rudder-max-deg </property>

  <channel name="yaw">
    <fcs_function name="rudder-position">
      <function>
        <description>rudder deflection, rad = clip(cmd,-1,1) * max * pi/180</description>
        <product>
          <max>
            <value>-1.0</value>
            <min><value>1.0</value><property>fcs/rudder-cmd-norm</property></min>
          </max>
          <property>gp/rudder-max-deg</property>
          <value>0.017453292519943295</value>
        </product>
      </function>
      <output>fcs/rudder-pos-rad</output>
    </fcs_function>
  </channel>

  <channel name="pitch">
    <aerosurface_scale name="elevator-position">
      <input>fcs/elevator-cmd-norm</input>
      <zero_centered>true</zero_centered>
      <range>
        <min>-0.5236</min>  <!-- -30 deg (trailing edge up) -->
        <max> 0.2967</max>  <!-- +17 deg (trailing edge down) -->
      </range>
      <clipto><min>-0.5236</min><max>0.2967</max></clipto>
      <output>fcs/elevator-pos-rad</output>
    </aerosurface_scale>
  </channel>

  <channel name="roll">
    <aerosurface_scale name="aileron-position">
      <input>fcs/aileron-cmd-norm</input>
      <zero_centered>true</zero_centered>
      <range>
        <min>-0.4363</min>  <!-- -25 deg -->
        <max> 0.4363</max>  <!-- +25 deg -->
      </range>
      <clipto><min>-0.4363</min><max>0.4363</max></clipto>
      <output>fcs/aileron-pos-rad</output>
    </aerosurface_scale>
  </channel>

</system>
