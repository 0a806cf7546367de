<?xml version="1.0" encoding="UTF-8" ?>
<!-- Plane Couette flow with fibres (PHYSICS.md section 3): simple shear G = 10 1/s for 2 s, i.e. 20 strain
     units, to check the SPH orientation tensors against the point solver (fibersph-orient) for the same
     constant velocity gradient L_xz = G. 2-D (x-z), periodic in x (8 mm), 16 fluid rows between
     3 moving wall rows at each side. Each particle row is its own mk: the fluid rows start with the exact
     linear velocity u(z) = G (z - zc), zc = 3.75 mm (initials), and every wall row slides at u of its own
     height (motion), so the whole particle field is linear from the first step and the flow is uniform
     shear everywhere, walls included. With the kernel-gradient correction the SPH velocity gradient of a
     linear field is exact, so what is left to see is the orientation itself. Fibres: aspect ratio 20,
     C_I = 0.01, IBOF, isotropic start, on the 8 middle rows (mk 4-11; at most 8 suspensions). Laminar viscosity 1e-4 m^2/s (the linear field
     feels none of it); c0 = 0.6 m/s, 11 times the fastest wall. -->
<case app="FiberSPH">
    <casedef>
        <constantsdef>
            <lattice bound="1" fluid="1" />
            <gravity x="0" y="0" z="0" units_comment="m/s^2" />
            <rhop0 value="1000" units_comment="kg/m^3" />
            <rhopgradient value="1" comment="1:Rhop0, 2:Water column, 3:Max. water height" />
            <hswl value="0" auto="true" />
            <gamma value="7" />
            <speedsystem value="0" auto="true" />
            <coefsound value="10" />
            <speedsound value="0.6" auto="false" comment="given: 11 times the fastest wall" />
            <coefh value="1.0" comment="h = coefh sqrt(2 dp^2) in 2-D" />
            <cflnumber value="0.2" />
            <h value="0" auto="true" />
            <b value="0" auto="true" />
            <massbound value="0" auto="true" />
            <massfluid value="0" auto="true" />
        </constantsdef>
        <mkconfig boundcount="6" fluidcount="16" />
        <geometry>
            <definition dp="0.0005" units_comment="metres (m)">
                <pointmin x="-0.001" y="0" z="-0.0020" />
                <pointmax x="0.0090" y="0" z="0.0095" />
            </definition>
            <commands>
                <mainlist>
                    <setdrawmode mode="full" />
                    <setmkbound mk="0" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0" y="0" z="-0.00050" />
                        <size x="0.00750" y="0" z="0" />
                    </drawbox>
                    <setmkbound mk="1" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0" y="0" z="-0.00100" />
                        <size x="0.00750" y="0" z="0" />
                    </drawbox>
                    <setmkbound mk="2" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0" y="0" z="-0.00150" />
                        <size x="0.00750" y="0" z="0" />
                    </drawbox>
                    <setmkbound mk="3" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0" y="0" z="0.00800" />
                        <size x="0.00750" y="0" z="0" />
                    </drawbox>
                    <setmkbound mk="4" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0" y="0" z="0.00850" />
                        <size x="0.00750" y="0" z="0" />
                    </drawbox>
                    <setmkbound mk="5" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0" y="0" z="0.00900" />
                        <size x="0.00750" y="0" z="0" />
                    </drawbox>
                    <setmkfluid mk="0" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0" y="0" z="0.00000" />
                        <size x="0.00750" y="0" z="0" />
                    </drawbox>
                    <setmkfluid mk="1" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0" y="0" z="0.00050" />
                        <size x="0.00750" y="0" z="0" />
                    </drawbox>
                    <setmkfluid mk="2" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0" y="0" z="0.00100" />
                        <size x="0.00750" y="0" z="0" />
                    </drawbox>
                    <setmkfluid mk="3" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0" y="0" z="0.00150" />
                        <size x="0.00750" y="0" z="0" />
                    </drawbox>
                    <setmkfluid mk="4" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0" y="0" z="0.00200" />
                        <size x="0.00750" y="0" z="0" />
                    </drawbox>
                    <setmkfluid mk="5" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0" y="0" z="0.00250" />
                        <size x="0.00750" y="0" z="0" />
                    </drawbox>
                    <setmkfluid mk="6" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0" y="0" z="0.00300" />
                        <size x="0.00750" y="0" z="0" />
                    </drawbox>
                    <setmkfluid mk="7" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0" y="0" z="0.00350" />
                        <size x="0.00750" y="0" z="0" />
                    </drawbox>
                    <setmkfluid mk="8" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0" y="0" z="0.00400" />
                        <size x="0.00750" y="0" z="0" />
                    </drawbox>
                    <setmkfluid mk="9" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0" y="0" z="0.00450" />
                        <size x="0.00750" y="0" z="0" />
                    </drawbox>
                    <setmkfluid mk="10" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0" y="0" z="0.00500" />
                        <size x="0.00750" y="0" z="0" />
                    </drawbox>
                    <setmkfluid mk="11" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0" y="0" z="0.00550" />
                        <size x="0.00750" y="0" z="0" />
                    </drawbox>
                    <setmkfluid mk="12" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0" y="0" z="0.00600" />
                        <size x="0.00750" y="0" z="0" />
                    </drawbox>
                    <setmkfluid mk="13" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0" y="0" z="0.00650" />
                        <size x="0.00750" y="0" z="0" />
                    </drawbox>
                    <setmkfluid mk="14" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0" y="0" z="0.00700" />
                        <size x="0.00750" y="0" z="0" />
                    </drawbox>
                    <setmkfluid mk="15" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0" y="0" z="0.00750" />
                        <size x="0.00750" y="0" z="0" />
                    </drawbox>
                </mainlist>
            </commands>
        </geometry>
        <initials>
            <velocity mkfluid="0" x="-0.0375" y="0" z="0" />
            <velocity mkfluid="1" x="-0.0325" y="0" z="0" />
            <velocity mkfluid="2" x="-0.0275" y="0" z="0" />
            <velocity mkfluid="3" x="-0.0225" y="0" z="0" />
            <velocity mkfluid="4" x="-0.0175" y="0" z="0" />
            <velocity mkfluid="5" x="-0.0125" y="0" z="0" />
            <velocity mkfluid="6" x="-0.0075" y="0" z="0" />
            <velocity mkfluid="7" x="-0.0025" y="0" z="0" />
            <velocity mkfluid="8" x="0.0025" y="0" z="0" />
            <velocity mkfluid="9" x="0.0075" y="0" z="0" />
            <velocity mkfluid="10" x="0.0125" y="0" z="0" />
            <velocity mkfluid="11" x="0.0175" y="0" z="0" />
            <velocity mkfluid="12" x="0.0225" y="0" z="0" />
            <velocity mkfluid="13" x="0.0275" y="0" z="0" />
            <velocity mkfluid="14" x="0.0325" y="0" z="0" />
            <velocity mkfluid="15" x="0.0375" y="0" z="0" />
        </initials>
        <motion>
            <objreal ref="0">
                <begin mov="1" start="0" />
                <mvrect id="1" duration="1000">
                    <vel x="-0.0425" y="0" z="0" />
                </mvrect>
            </objreal>
            <objreal ref="1">
                <begin mov="1" start="0" />
                <mvrect id="1" duration="1000">
                    <vel x="-0.0475" y="0" z="0" />
                </mvrect>
            </objreal>
            <objreal ref="2">
                <begin mov="1" start="0" />
                <mvrect id="1" duration="1000">
                    <vel x="-0.0525" y="0" z="0" />
                </mvrect>
            </objreal>
            <objreal ref="3">
                <begin mov="1" start="0" />
                <mvrect id="1" duration="1000">
                    <vel x="0.0425" y="0" z="0" />
                </mvrect>
            </objreal>
            <objreal ref="4">
                <begin mov="1" start="0" />
                <mvrect id="1" duration="1000">
                    <vel x="0.0475" y="0" z="0" />
                </mvrect>
            </objreal>
            <objreal ref="5">
                <begin mov="1" start="0" />
                <mvrect id="1" duration="1000">
                    <vel x="0.0525" y="0" z="0" />
                </mvrect>
            </objreal>
        </motion>
    </casedef>
    <execution>
        <parameters>
            <parameter key="StepAlgorithm" value="2" comment="1:Verlet, 2:Symplectic" />
            <parameter key="Kernel" value="2" comment="1:Cubic Spline, 2:Wendland" />
            <parameter key="ViscoTreatment" value="3" comment="1:Artificial, 2:Laminar+SPS, 3:Laminar" />
            <parameter key="Visco" value="1e-4" />
            <parameter key="ViscoBoundFactor" value="1" />
            <parameter key="DensityDT" value="1" comment="0:None, 1:Molteni, 2:Fourtakas, 3:Fourtakas(full)" />
            <parameter key="DensityDTvalue" value="0.1" />
            <parameter key="VelocityGradientCorrection" value="1" comment="exact gradient of a linear field" />
            <parameter key="TimeMax" value="2" units_comment="seconds (20 strain units)" />
            <parameter key="TimeOut" value="0.1" units_comment="seconds" />
            <parameter key="XPeriodicIncY" value="0" comment="x is periodic" />
            <parameter key="XPeriodicIncZ" value="0" />
        </parameters>
        <special>
            <fibres mkfluid="4">
                <volumefraction value="0.005" />
                <aspectratio value="20" />
                <interaction value="0.01" />
                <closure value="ibof" />
                <initial value="isotropic" />
                <viscosity value="none" />
            </fibres>
            <fibres mkfluid="5">
                <volumefraction value="0.005" />
                <aspectratio value="20" />
                <interaction value="0.01" />
                <closure value="ibof" />
                <initial value="isotropic" />
                <viscosity value="none" />
            </fibres>
            <fibres mkfluid="6">
                <volumefraction value="0.005" />
                <aspectratio value="20" />
                <interaction value="0.01" />
                <closure value="ibof" />
                <initial value="isotropic" />
                <viscosity value="none" />
            </fibres>
            <fibres mkfluid="7">
                <volumefraction value="0.005" />
                <aspectratio value="20" />
                <interaction value="0.01" />
                <closure value="ibof" />
                <initial value="isotropic" />
                <viscosity value="none" />
            </fibres>
            <fibres mkfluid="8">
                <volumefraction value="0.005" />
                <aspectratio value="20" />
                <interaction value="0.01" />
                <closure value="ibof" />
                <initial value="isotropic" />
                <viscosity value="none" />
            </fibres>
            <fibres mkfluid="9">
                <volumefraction value="0.005" />
                <aspectratio value="20" />
                <interaction value="0.01" />
                <closure value="ibof" />
                <initial value="isotropic" />
                <viscosity value="none" />
            </fibres>
            <fibres mkfluid="10">
                <volumefraction value="0.005" />
                <aspectratio value="20" />
                <interaction value="0.01" />
                <closure value="ibof" />
                <initial value="isotropic" />
                <viscosity value="none" />
            </fibres>
            <fibres mkfluid="11">
                <volumefraction value="0.005" />
                <aspectratio value="20" />
                <interaction value="0.01" />
                <closure value="ibof" />
                <initial value="isotropic" />
                <viscosity value="none" />
            </fibres>
        </special>
    </execution>
</case>
