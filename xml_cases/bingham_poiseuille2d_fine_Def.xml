<?xml version="1.0" encoding="UTF-8" ?>
<!-- Bingham plane Poiseuille flow at the resolution where SPH meets the analytic solution
     (PHYSICS.md section 4; the validation test BinghamPoiseuilleMatchesAnalyticPlug): the case of
     bingham_poiseuille2d_implicit_Def.xml (m = 100 s, implicit viscosity) with dp = H/40 =
     0.125 mm, the kernel-corrected velocity gradient, the harmonic pair viscosity and the
     first-moment correction of the laminar form (bench/results/bingham_poiseuille_study.md):
     without it the sliding particle rows, displaced by ~5e-3 dp, swing the plug half-width
     between -1.7 % and +1.2 % (-1.5 % at t = 0.06 s); with it, from t = 0.05 s on: plug velocity
     +0.05 to +0.34 %, half-width +0.03 to +0.50 %, RMS 0.6-0.7 %. At dp = H/10 the half-width is
     far off (the yield surface is smeared over the kernel), at H/20 -4 %. -->
<case app="FiberSPH">
    <casedef>
        <constantsdef>
            <lattice bound="1" fluid="1" />
            <gravity x="10" y="0" z="0" units_comment="m/s^2" />
            <rhop0 value="1000" units_comment="kg/m^3" />
            <rhopgradient value="1" comment="1:Rhop0, 2:Water column, 3:Max. water height" />
            <hswl value="0" auto="true" />
            <gamma value="7" />
            <speedsystem value="0" auto="true" />
            <coefsound value="10" />
            <speedsound value="1.0" auto="false" comment="given: the body force gives no useful wave speed" />
            <coefh value="1.0" comment="h = coefh sqrt(2 dp^2) in 2-D" />
            <cflnumber value="0.2" />
            <h value="0" auto="true" />
            <b value="0" auto="true" />
            <massbound value="0" auto="true" />
            <massfluid value="0" auto="true" />
        </constantsdef>
        <mkconfig boundcount="240" fluidcount="9" />
        <geometry>
            <definition dp="0.000125" units_comment="metres (m)">
                <pointmin x="-0.001" y="0" z="-0.002" />
                <pointmax x="0.01" y="0" z="0.012" />
            </definition>
            <commands>
                <mainlist>
                    <setdrawmode mode="full" />
                    <setmkbound mk="0" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0" y="0" z="-0.001" />
                        <size x="0.0075" y="0" z="0.001" />
                    </drawbox>
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0" y="0" z="0.01" />
                        <size x="0.0075" y="0" z="0.001" />
                    </drawbox>
                    <setmkfluid mk="0" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0" y="0" z="0.000125" />
                        <size x="0.0075" y="0" z="0.00975" />
                    </drawbox>
                </mainlist>
            </commands>
        </geometry>
    </casedef>
    <execution>
        <parameters>
            <parameter key="StepAlgorithm" value="2" comment="1:Verlet, 2:Symplectic (leapfrog Verlet is unstable for viscosity-dominated flow)" />
            <parameter key="VerletSteps" value="40" />
            <parameter key="Kernel" value="1" comment="1:Cubic Spline, 2:Wendland" />
            <parameter key="ViscoTreatment" value="3" comment="1:Artificial, 2:Laminar+SPS, 3:Laminar" />
            <parameter key="Visco" value="0" comment="unused: the phase gives the viscosity" />
            <parameter key="ViscoBoundFactor" value="1" />
            <parameter key="DensityDT" value="0" comment="0:None, 1:Molteni, 2:Fourtakas, 3:Fourtakas(full)" />
            <parameter key="DensityDTvalue" value="0.1" />
            <parameter key="Shifting" value="0" />
            <parameter key="CoefDtMin" value="0.05" />
            <parameter key="DtIni" value="0" />
            <parameter key="DtMin" value="0" />
            <parameter key="DtFixed" value="0" />
            <parameter key="VelocityGradientCorrection" value="1" comment="fluid neighbours, kernel-gradient corrected" />
            <parameter key="NNViscosityMean" value="harmonic" comment="pair viscosity across the yield surface" />
            <parameter key="NNViscousFirstMoment" value="1" comment="exact for linear fields on uneven rows" />
            <parameter key="TimeMax" value="0.06" units_comment="seconds" />
            <parameter key="TimeOut" value="0.01" units_comment="seconds" />
            <parameter key="PartsOutMax" value="1" />
            <parameter key="RhopOutMin" value="700" />
            <parameter key="RhopOutMax" value="1300" />
            <parameter key="XPeriodicIncY" value="0" comment="x is periodic" />
            <parameter key="XPeriodicIncZ" value="0" />
            <parameter key="ViscoImplicit" value="1" comment="backward-Euler viscous term: no viscous step limit" />
            <parameter key="ViscoImplicitTolerance" value="1e-6" comment="velocity error / velocity per solve" />
            <parameter key="ViscoImplicitMaxIter" value="1000" />
            <parameter key="ViscoImplicitPicard" value="0" comment="0: viscosity lagged from the start of each update" />
            <parameter key="ViscoImplicitPrecond" value="jacobi" />
        </parameters>
        <special>
            <nnphases>
                <phase mkfluid="0">
                    <rhop value="1000" />
                    <visco value="0.001" comment="kinematic plastic viscosity, m^2/s (1 Pa s)" />
                    <tau_yield value="0.025" comment="yield stress / density, Pa m^3/kg (25 Pa)" />
                    <HBP_m value="100" comment="Papanastasiou exponent, s" />
                    <HBP_n value="1" comment="1: Bingham" />
                </phase>
            </nnphases>
        </special>
    </execution>
</case>
