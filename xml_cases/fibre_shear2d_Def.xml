<?xml version="1.0" encoding="UTF-8" ?>
<!-- Fibre orientation in start-up plane Poiseuille flow (PHYSICS.md sections 3 and 4): Newtonian fluid (nu = 1e-4 m^2/s) between plates at z = 0 and z = 1 cm, driven from rest by a body force of 0.16 m/s^2 along x (peak velocity 2 cm/s at steady state, Re = 2), periodic in x (period 12 dp). The velocity gradient du/dz(z, t) is known from the series solution (Morris et al. 1997), so the orientation of each particle can be checked against the Folgar-Tucker ODE integrated along it. Three fluid layers: mk 0 (bottom) carries fibres (r_e = 10, C_I = 0.01, IBOF, an anisotropic initial state), mk 1 (middle) carries none, mk 2 (top) carries fibres (r_e = 20, C_I = 0, hybrid, isotropic). viscosity none: the fibres do not change the flow, which stays the Newtonian reference. -->
<case app="FiberSPH">
    <casedef>
        <constantsdef>
            <lattice bound="1" fluid="1" />
            <gravity x="0.16" y="0" z="0" units_comment="m/s^2" />
            <rhop0 value="1000" units_comment="kg/m^3" />
            <rhopgradient value="1" comment="1:Rhop0, 2:Water column, 3:Max. water height" />
            <hswl value="0" auto="true" />
            <gamma value="7" />
            <speedsystem value="0" auto="true" />
            <coefsound value="10" />
            <speedsound value="0.25" auto="false" comment="given: 12.5 times the peak velocity" />
            <coefh value="1.0" comment="h = coefh sqrt(2 dp^2) in 2-D" />
            <cflnumber value="0.2" />
            <h value="0" auto="true" />
            <b value="0" auto="true" />
            <massbound value="0" auto="true" />
            <massfluid value="0" auto="true" />
        </constantsdef>
        <mkconfig boundcount="240" fluidcount="9" />
        <geometry>
            <definition dp="0.0005" units_comment="metres (m)">
                <pointmin x="-0.001" y="0" z="-0.002" />
                <pointmax x="0.007" y="0" z="0.012" />
            </definition>
            <commands>
                <mainlist>
                    <setdrawmode mode="full" />
                    <setmkbound mk="0" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0" y="0" z="-0.001" />
                        <size x="0.0055" y="0" z="0.001" />
                    </drawbox>
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0" y="0" z="0.01" />
                        <size x="0.0055" y="0" z="0.001" />
                    </drawbox>
                    <setmkfluid mk="0" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0" y="0" z="0.0005" />
                        <size x="0.0055" y="0" z="0.003" />
                    </drawbox>
                    <setmkfluid mk="1" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0" y="0" z="0.004" />
                        <size x="0.0055" y="0" z="0.002" />
                    </drawbox>
                    <setmkfluid mk="2" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0" y="0" z="0.0065" />
                        <size x="0.0055" y="0" z="0.003" />
                    </drawbox>
                </mainlist>
            </commands>
        </geometry>
    </casedef>
    <execution>
        <special>
            <fibres mkfluid="0">
                <volumefraction value="0.005" />
                <aspectratio value="10" />
                <interaction value="0.01" />
                <closure value="ibof" />
                <initial value="0.3 0.2 0.5 0 0.1 0" />
                <viscosity value="none" />
            </fibres>
            <fibres mkfluid="2">
                <volumefraction value="0.005" />
                <aspectratio value="20" />
                <interaction value="0" />
                <closure value="hybrid" />
                <initial value="isotropic" />
                <viscosity value="none" />
            </fibres>
        </special>
        <parameters>
            <parameter key="StepAlgorithm" value="2" comment="1:Verlet, 2:Symplectic" />
            <parameter key="VerletSteps" value="40" />
            <parameter key="Kernel" value="1" comment="1:Cubic Spline, 2:Wendland" />
            <parameter key="ViscoTreatment" value="3" comment="1:Artificial, 2:Laminar+SPS, 3:Laminar" />
            <parameter key="Visco" value="1e-4" comment="kinematic viscosity nu, m^2/s" />
            <parameter key="ViscoBoundFactor" value="1" />
            <parameter key="DensityDT" value="0" comment="0:None, 1:Molteni, 2:Fourtakas, 3:Fourtakas(full)" />
            <parameter key="DensityDTvalue" value="0.1" />
            <parameter key="Shifting" value="0" />
            <parameter key="VelocityGradientCorrection" value="0" comment="1: corrected, fluid neighbours only" />
            <parameter key="CoefDtMin" value="0.05" />
            <parameter key="DtIni" value="0" />
            <parameter key="DtMin" value="0" />
            <parameter key="DtFixed" value="0" />
            <parameter key="TimeMax" value="0.6" units_comment="seconds" />
            <parameter key="TimeOut" value="0.1" units_comment="seconds" />
            <parameter key="PartsOutMax" value="1" />
            <parameter key="RhopOutMin" value="700" />
            <parameter key="RhopOutMax" value="1300" />
            <parameter key="XPeriodicIncY" value="0" comment="x is periodic" />
            <parameter key="XPeriodicIncZ" value="0" />
        </parameters>
    </execution>
</case>
