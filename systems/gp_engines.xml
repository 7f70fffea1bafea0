<?xml version="1.0"?>
<!--
  gp_engines - the paper's two-state engine automaton (running / shut down) with a
  first-order spool-down, optional thrust reverser and automatic ground spoilers.

  State per engine (i = left, right):
    running_i = 1 while simulation/sim-time-sec < cutoff-time_i, then 0 (never returns to 1).
  Thrust per engine (lbf; applied by the aircraft's external forces thrust_left/right, +x body):
    running   : T = thrust-max
    shut down : dT/dt = (T_target - T)/tau,  T(t_c) = thrust-max,
                T_target = 0, or -fraction*thrust-max once the reverser delay has passed
                (reverser enabled).
  The shut-down branch is written as the exact solution of that ODE, evaluated at the
  frame time (s = time since cut-off):
      T(s) = Tmax e^(-s/tau) - rev * f Tmax (1 - e^(-(s-d)/tau)) * [s >= d]
  so the thrust samples are exact at any simulation rate and for a cut-off time that does
  not fall on a frame boundary.  (JSBSim's <lag_filter> uses the Tustin rule
  y_k = (u_k + u_k-1) dt/tau/(2+dt/tau) + y_k-1 (2-dt/tau)/(2+dt/tau): a good pole, but it
  spreads an input step over half a frame and needs the input history; not used here.)
  A frame computed at sim-time t applies its thrust over [t, t+dt] (JSBSim increments the
  time before it runs the models).

  Spoilers: fcs/spoiler-pos-norm = 1 once sim-time >= min(cut-off times) + spoilers/delay-s
  when gp/spoilers/enabled = 1; otherwise the manual fcs/spoiler-cmd-norm (0..1, default 0).

  All inputs are declared properties with defaults; set them from Python after loading the
  model (before or during the run).  Note: fdm.reset_to_initial_conditions() restores these
  XML defaults; run_ic() does not.
-->
<system name="gp_engines">

  <!-- ~~~ inputs ~~~ -->
  <!-- 111 kN per engine (the paper's value) = 24 954 lbf -->
  <property value="24954">  gp/engine/thrust-max-lbf </property>
  <!-- spool-down time constant, s: estimate (turbofan take-off to idle in about 4-5 s) -->
  <property value="1.5">    gp/engine/spool-tau-s </property>
  <!-- optional per-engine time constants, s: 0 = use gp/engine/spool-tau-s -->
  <property value="0">      gp/engine-left/spool-tau-s </property>
  <property value="0">      gp/engine-right/spool-tau-s </property>
  <!-- cut-off times, s (1e9 = never) -->
  <property value="1e9">    gp/engine-left/cutoff-time-s </property>
  <property value="1e9">    gp/engine-right/cutoff-time-s </property>
  <!-- reverser: enabled 0/1, reverse thrust as a fraction of thrust-max (estimate),
       delay after the cut-off until reverse thrust is commanded, s (estimate) -->
  <property value="0">      gp/reverser/enabled </property>
  <property value="0.3">    gp/reverser/fraction </property>
  <property value="2">      gp/reverser/delay-s </property>
  <!-- ground spoilers: enabled 0/1, delay after the first cut-off, s (estimate) -->
  <property value="0">      gp/spoilers/enabled </property>
  <property value="1">      gp/spoilers/delay-s </property>

  <!-- ~~~ left engine ~~~ -->
  <channel name="engine-left">
    <fcs_function name="engine-left-running">
      <function>
        <lt>
          <property>simulation/sim-time-sec</property>
          <property>gp/engine-left/cutoff-time-s</property>
        </lt>
      </function>
      <output>gp/engine-left/running</output>
    </fcs_function>

    <fcs_function name="engine-left-time-since-cutoff">
      <function>
        <max>
          <value>0.0</value>
          <difference>
            <property>simulation/sim-time-sec</property>
            <property>gp/engine-left/cutoff-time-s</property>
          </difference>
        </max>
      </function>
      <output>gp/engine-left/time-since-cutoff-s</output>
    </fcs_function>

    <fcs_function name="engine-left-tau">
      <function>
        <ifthen>
          <gt><property>gp/engine-left/spool-tau-s</property><value>0.0</value></gt>
          <property>gp/engine-left/spool-tau-s</property>
          <property>gp/engine/spool-tau-s</property>
        </ifthen>
      </function>
      <output>gp/engine-left/tau-s</output>
    </fcs_function>

    <fcs_function name="engine-left-reverser-active">
      <function>
        <product>
          <property>gp/reverser/enabled</property>
          <not><property>gp/engine-left/running</property></not>
          <ge>
            <property>gp/engine-left/time-since-cutoff-s</property>
            <property>gp/reverser/delay-s</property>
          </ge>
        </product>
      </function>
      <output>gp/engine-left/reverser-active</output>
    </fcs_function>

    <fcs_function name="engine-left-thrust">
      <function>
        <ifthen>
          <property>gp/engine-left/running</property>
          <property>gp/engine/thrust-max-lbf</property>
          <difference>
            <product>
              <property>gp/engine/thrust-max-lbf</property>
              <exp>
                <quotient>
                  <product><value>-1.0</value><property>gp/engine-left/time-since-cutoff-s</property></product>
                  <property>gp/engine-left/tau-s</property>
                </quotient>
              </exp>
            </product>
            <product>
              <property>gp/engine-left/reverser-active</property>
              <property>gp/reverser/fraction</property>
              <property>gp/engine/thrust-max-lbf</property>
              <difference>
                <value>1.0</value>
                <exp>
                  <quotient>
                    <difference>
                      <property>gp/reverser/delay-s</property>
                      <property>gp/engine-left/time-since-cutoff-s</property>
                    </difference>
                    <property>gp/engine-left/tau-s</property>
                  </quotient>
                </exp>
              </difference>
            </product>
          </difference>
        </ifthen>
      </function>
      <output>gp/engine-left/thrust-lbf</output>
    </fcs_function>
  </channel>

  <!-- ~~~ right engine ~~~ -->
  <channel name="engine-right">
    <fcs_function name="engine-right-running">
      <function>
        <lt>
          <property>simulation/sim-time-sec</property>
          <property>gp/engine-right/cutoff-time-s</property>
        </lt>
      </function>
      <output>gp/engine-right/running</output>
    </fcs_function>

    <fcs_function name="engine-right-time-since-cutoff">
      <function>
        <max>
          <value>0.0</value>
          <difference>
            <property>simulation/sim-time-sec</property>
            <property>gp/engine-right/cutoff-time-s</property>
          </difference>
        </max>
      </function>
      <output>gp/engine-right/time-since-cutoff-s</output>
    </fcs_function>

    <fcs_function name="engine-right-tau">
      <function>
        <ifthen>
          <gt><property>gp/engine-right/spool-tau-s</property><value>0.0</value></gt>
          <property>gp/engine-right/spool-tau-s</property>
          <property>gp/engine/spool-tau-s</property>
        </ifthen>
      </function>
      <output>gp/engine-right/tau-s</output>
    </fcs_function>

    <fcs_function name="engine-right-reverser-active">
      <function>
        <product>
          <property>gp/reverser/enabled</property>
          <not><property>gp/engine-right/running</property></not>
          <ge>
            <property>gp/engine-right/time-since-cutoff-s</property>
            <property>gp/reverser/delay-s</property>
          </ge>
        </product>
      </function>
      <output>gp/engine-right/reverser-active</output>
    </fcs_function>

    <fcs_function name="engine-right-thrust">
      <function>
        <ifthen>
          <property>gp/engine-right/running</property>
          <property>gp/engine/thrust-max-lbf</property>
          <difference>
            <product>
              <property>gp/engine/thrust-max-lbf</property>
              <exp>
                <quotient>
                  <product><value>-1.0</value><property>gp/engine-right/time-since-cutoff-s</property></product>
                  <property>gp/engine-right/tau-s</property>
                </quotient>
              </exp>
            </product>
            <product>
              <property>gp/engine-right/reverser-active</property>
              <property>gp/reverser/fraction</property>
              <property>gp/engine/thrust-max-lbf</property>
              <difference>
                <value>1.0</value>
                <exp>
                  <quotient>
                    <difference>
                      <property>gp/reverser/delay-s</property>
                      <property>gp/engine-right/time-since-cutoff-s</property>
                    </difference>
                    <property>gp/engine-right/tau-s</property>
                  </quotient>
                </exp>
              </difference>
            </product>
          </difference>
        </ifthen>
      </function>
      <output>gp/engine-right/thrust-lbf</output>
    </fcs_function>
  </channel>

  <!-- ~~~ ground spoilers ~~~ -->
  <channel name="spoilers">
    <fcs_function name="spoilers-auto">
      <function>
        <product>
          <property>gp/spoilers/enabled</property>
          <ge>
            <property>simulation/sim-time-sec</property>
            <sum>
              <min>
                <property>gp/engine-left/cutoff-time-s</property>
                <property>gp/engine-right/cutoff-time-s</property>
              </min>
              <property>gp/spoilers/delay-s</property>
            </sum>
          </ge>
        </product>
      </function>
      <output>gp/spoilers/auto-deployed</output>
    </fcs_function>

    <fcs_function name="spoilers-position">
      <function>
        <max>
          <property>gp/spoilers/auto-deployed</property>
          <min>
            <value>1.0</value>
            <max><value>0.0</value><property>fcs/spoiler-cmd-norm</property></max>
          </min>
        </max>
      </function>
      <output>fcs/spoiler-pos-norm</output>
    </fcs_function>
  </channel>

</system>
