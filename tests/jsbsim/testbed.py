"""The JSBSim files of the test aircraft "testbed": a body with one electric motor driving the
exported propeller, held still in the air (forces/hold-down, which also zeroes its velocity) in
a steady wind that gives the airspeed, alpha and beta, while the propeller spins up to the
motor's power. Written into a JSBSim root directory (aircraft/, engine/); none of it comes from
JSBSim."""
import math
import os

FT = 0.3048  # m
HUB_LOCATION_IN = (0.0, 0.0, 0.0)  # at the CG: the external moments are then the propeller's own

AIRCRAFT = """<?xml version="1.0"?>
<fdm_config name="{aircraft}" version="2.0" release="ALPHA">
  <fileheader><author>propload tests</author><description>a propeller test stand in the air</description></fileheader>
  <metrics>
    <wingarea unit="FT2"> 100 </wingarea> <wingspan unit="FT"> 30 </wingspan> <chord unit="FT"> 3.3 </chord>
    <htailarea unit="FT2"> 0 </htailarea> <htailarm unit="FT"> 0 </htailarm>
    <vtailarea unit="FT2"> 0 </vtailarea> <vtailarm unit="FT"> 0 </vtailarm>
    <location name="AERORP" unit="IN"> <x> 0 </x> <y> 0 </y> <z> 0 </z> </location>
    <location name="EYEPOINT" unit="IN"> <x> 0 </x> <y> 0 </y> <z> 0 </z> </location>
    <location name="VRP" unit="IN"> <x> 0 </x> <y> 0 </y> <z> 0 </z> </location>
  </metrics>
  <mass_balance>
    <ixx unit="SLUG*FT2"> 5000 </ixx> <iyy unit="SLUG*FT2"> 5000 </iyy> <izz unit="SLUG*FT2"> 5000 </izz>
    <emptywt unit="LBS"> 20000 </emptywt>
    <location name="CG" unit="IN"> <x> 0 </x> <y> 0 </y> <z> 0 </z> </location>
  </mass_balance>
  <ground_reactions/>
  <propulsion>
    <engine file="testbed_motor">
      <thruster file="{propeller}">
        <sense> {sense} </sense>
        <location unit="IN"> <x> {hx} </x> <y> {hy} </y> <z> {hz} </z> </location>
        <orient unit="DEG"> <roll> 0 </roll> <pitch> 0 </pitch> <yaw> 0 </yaw> </orient>
      </thruster>
    </engine>
  </propulsion>
  <aerodynamics/>
  <external_reactions file="{propeller}_inclined_flow"/>
  <output name="{aircraft}.csv" type="CSV" rate="20">
{outputs}
  </output>
</fdm_config>
"""

MOTOR = """<?xml version="1.0"?>
<electric_engine name="testbed_motor">
  <power unit="WATTS"> {power_w} </power>
</electric_engine>
"""

INITIAL = """<?xml version="1.0"?>
<initialize name="{name}">
  <ubody unit="FT/SEC"> 0 </ubody> <vbody unit="FT/SEC"> 0 </vbody> <wbody unit="FT/SEC"> 0 </wbody>
  <latitude unit="DEG"> 0 </latitude> <longitude unit="DEG"> 0 </longitude>
  <phi unit="DEG"> 0 </phi> <theta unit="DEG"> 0 </theta> <psi unit="DEG"> 0 </psi>
  <altitude unit="FT"> 3000 </altitude>
</initialize>
"""

SCRIPT = """<?xml version="1.0"?>
<runscript name="{name}">
  <use aircraft="{aircraft}" initialize="{name}"/>
  <run start="0" end="{end_s}" dt="0.008333333333333333">
    <event name="set up">
      <condition> simulation/sim-time-sec ge 0 </condition>
      <set name="forces/hold-down" value="1"/>
      <set name="atmosphere/wind-north-fps" value="{wind_north}"/>
      <set name="atmosphere/wind-east-fps" value="{wind_east}"/>
      <set name="atmosphere/wind-down-fps" value="{wind_down}"/>
      <set name="fcs/throttle-cmd-norm" value="{throttle}"/>
      <set name="propulsion/engine[0]/blade-angle" value="{blade_angle_deg}"/>
    </event>
  </run>
</runscript>
"""

OUTPUTS = ["simulation/sim-time-sec", "propulsion/engine[0]/advance-ratio",
           "propulsion/engine[0]/blade-angle", "propulsion/engine[0]/propeller-rpm",
           "propulsion/engine[0]/thrust-coefficient", "propulsion/engine[0]/thrust-lbs",
           "propulsion/engine[0]/propeller-power-ftlbps", "atmosphere/rho-slugs_ft3",
           "aero/alpha-rad", "aero/beta-rad", "velocities/u-aero-fps", "velocities/v-aero-fps",
           "velocities/w-aero-fps", "forces/fbx-external-lbs", "forces/fby-external-lbs",
           "forces/fbz-external-lbs", "moments/l-external-lbsft", "moments/m-external-lbsft",
           "moments/n-external-lbsft", "propload/engine[0]/J", "propload/engine[0]/CFy",
           "propload/engine[0]/CFz", "propload/engine[0]/CMy", "propload/engine[0]/CMz"]

MAX_POWER_W = 2.0e7


def write(path, text):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write(text)


def write_aircraft(root, aircraft, propeller, sense):
    """The aircraft and motor files; propeller names the exported files in engine/ and in the
    aircraft's folder (NAME_inclined_flow.xml), sense is the propeller's (1 or -1)."""
    outputs = "\n".join(f"    <property> {p} </property>" for p in OUTPUTS)
    hx, hy, hz = HUB_LOCATION_IN
    write(f"{root}/aircraft/{aircraft}/{aircraft}.xml",
          AIRCRAFT.format(aircraft=aircraft, propeller=propeller, sense=sense, hx=hx, hy=hy, hz=hz,
                          outputs=outputs))
    write(f"{root}/engine/testbed_motor.xml", MOTOR.format(power_w=MAX_POWER_W))


def write_run(root, aircraft, name, airspeed_mps, alpha_rad, beta_rad, power_w, blade_angle_deg,
              end_s):
    """A script and its initial state: the body still, level, heading north, in the wind that
    makes its air velocity (JSBSim's body axes: u forward, v right, w down, here north, east,
    down) airspeed at alpha and beta; the motor at power_w."""
    V = airspeed_mps / FT
    u = V * math.cos(alpha_rad) * math.cos(beta_rad)
    v = V * math.sin(beta_rad)
    w = V * math.sin(alpha_rad) * math.cos(beta_rad)
    write(f"{root}/aircraft/{aircraft}/{name}.xml",
          INITIAL.format(name=name))
    script = f"{root}/scripts/{name}.xml"
    write(script, SCRIPT.format(aircraft=aircraft, name=name, end_s=end_s, throttle=power_w / MAX_POWER_W,
                                wind_north=-u, wind_east=-v, wind_down=-w,
                                blade_angle_deg=blade_angle_deg))
    return script
