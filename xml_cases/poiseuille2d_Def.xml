<?xml version="1.0" encoding="UTF-8" ?>
<!-- Newtonian plane Poiseuille flow between plates at z = 0 and z = 1 mm (Morris et al. 1997), driven by a body force of 1e-4 m/s^2 along x, periodic in x (period 16 dp). The first boundary layer of each plate lies on the wall; fluid fills the gap on the lattice between them. Reference: the series solution. -->
<case app="FiberSPH">
    <casedef>
        <constantsdef>
            <lattice bound="1" fluid="1" />
            <gravity x="0.0001" y="0" z="0" units_comment="m/s^2" />
            <rhop0 value="1000" units_comment="kg/m^3" />
            <rhopgradient value="1" comment="1:Rhop0, 2:Water column, 3:Max. water height" />
            <hswl value="0" auto="true" />
            <gamma value="7" />
            <speedsystem value="0" auto="true" />
            <coefsound value="10" />
            <speedsound value="0.00125" auto="false" comment="given: the body force gives no useful wave speed" />
            <coefh value="1.0" comment="h = coefh sqrt(2 dp^2) in 2-D" />
            <cflnumber value="0.2" />
            <h value="0" auto="true" />
            <b value="0" auto="true" />
            <massbound value="0" auto="true" />
            <massfluid value="0" auto="true" />
        </constantsdef>
        <mkconfig boundcount="240" fluidcount="9" />
        <geometry>
            <definition dp="1e-05" units_comment="metres (m)">
                <pointmin x="-0.0001" y="0" z="-0.0001" />
                <pointmax x="0.0011" y="0" z="0.0011" />
            </definition>
            <commands>
                <mainlist>
                    <setdrawmode mode="full" />
                    <setmkbound mk="0" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0" y="0" z="-2e-05" />
                        <size x="0.00015" y="0" z="2e-05" />
                    </drawbox>
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0" y="0" z="0.001" />
                        <size x="0.00015" y="0" z="2e-05" />
                    </drawbox>
                    <setmkfluid mk="0" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0" y="0" z="1e-05" />
                        <size x="0.00015" y="0" z="0.00098" />
                    </drawbox>
                </mainlist>
            </commands>
        </geometry>
    </casedef>
    <execution>
        <parameters>
            <parameter key="StepAlgorithm" value="2" comment="1:Verlet, 2:Symplectic" />
            <parameter key="VerletSteps" value="40" />
            <parameter key="Kernel" value="1" comment="1:Cubic Spline, 2:Wendland" />
            <parameter key="ViscoTreatment" value="3" comment="1:Artificial, 2:Laminar+SPS, 3:Laminar" />
            <parameter key="Visco" value="1e-6" comment="kinematic viscosity nu" />
            <parameter key="ViscoBoundFactor" value="1" />
            <parameter key="DensityDT" value="0" comment="0:None, 1:Molteni, 2:Fourtakas, 3:Fourtakas(full)" />
            <parameter key="DensityDTvalue" value="0.1" />
            <parameter key="Shifting" value="0" />
            <parameter key="CoefDtMin" value="0.05" />
            <parameter key="DtIni" value="0" />
            <parameter key="DtMin" value="0" />
            <parameter key="DtFixed" value="0" />
            <parameter key="TimeMax" value="0.5" units_comment="seconds" />
            <parameter key="TimeOut" value="0.05" units_comment="seconds" />
            <parameter key="PartsOutMax" value="1" />
            <parameter key="RhopOutMin" value="700" />
            <parameter key="RhopOutMax" value="1300" />
            <parameter key="XPeriodicIncY" value="0" comment="x is periodic" />
            <parameter key="XPeriodicIncZ" value="0" />
        </parameters>
    </execution>
</case>
