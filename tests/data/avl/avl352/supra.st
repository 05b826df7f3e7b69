 ---------------------------------------------------------------
 Vortex Lattice Output -- Total Forces

 Configuration: Supra 3.4m F3J                                              
     # Surfaces =   7
     # Strips   =  88
     # Vortices = 604

  Sref =  1034.0       Cref =  7.6000       Bref =  133.86    
  Xref =  3.7497       Yref =  0.0000       Zref =  1.6036    

 Standard axis orientation,  X fwd, Z down         

 Run case:  -unnamed-                              

  Alpha =   0.72177     pb/2V =  -0.00000     p'b/2V =  -0.00000
  Beta  =   0.00000     qc/2V =  -0.00000
  Mach  =     0.000     rb/2V =  -0.00000     r'b/2V =  -0.00000

  CXtot =  -0.01288     Cltot =  -0.00000     Cl'tot =  -0.00000
  CYtot =  -0.00000     Cmtot =  -0.00000
  CZtot =  -0.40267     Cntot =   0.00000     Cn'tot =   0.00000

  CLtot =   0.40248
  CDtot =   0.01796
  CDvis =   0.01500     CDind = 0.0029552
  CLff  =   0.40206     CDff  = 0.0029616    | Trefftz
  CYff  =   0.00000         e =    1.0026    | Plane  

   flap            =   0.00000
   aileron         =   0.00000
   elevator        =   0.17315
   rudder          =   0.00000

   twist           =   0.00000
 ---------------------------------------------------------------

 Stability-axis derivatives...

                             alpha                beta
                  ----------------    ----------------
 z' force CL |    CLa =   5.948802    CLb =  -0.000000
 y  force CY |    CYa =   0.000000    CYb =  -0.233765
 x  force CD |    CDa =   0.086802    CDb =  -0.000000
 x' mom.  Cl'|    Cla =  -0.000000    Clb =  -0.117811
 y  mom.  Cm |    Cma =  -0.451204    Cmb =  -0.000000
 z' mom.  Cn'|    Cna =   0.000000    Cnb =   0.051799

                     roll rate  p'      pitch rate  q'        yaw rate  r'
                  ----------------    ----------------    ----------------
 z' force CL |    CLp =  -0.000000    CLq =   8.212772    CLr =  -0.000000
 y  force CY |    CYp =  -0.211791    CYq =  -0.000000    CYr =   0.161656
 x  force CD |    CDp =  -0.000000    CDq =   0.112222    CDr =   0.000000
 x' mom.  Cl'|    Clp =  -0.652598    Clq =  -0.000000    Clr =   0.102932
 y  mom.  Cm |    Cmp =  -0.000000    Cmq = -16.931230    Cmr =   0.000000
 z' mom.  Cn'|    Cnp =  -0.039840    Cnq =  -0.000000    Cnr =  -0.040884

                  flap         d01     aileron      d02     elevator     d03     rudder       d04 
                  ----------------    ----------------    ----------------    ----------------
 z' force CL |   CLd01 =   0.053413   CLd02 =  -0.000000   CLd03 =   0.007116   CLd04 =   0.000000
 y  force CY |   CYd01 =   0.000000   CYd02 =   0.003179   CYd03 =   0.000000   CYd04 =  -0.002903
 x  force CD |   CDd01 =   0.000786   CDd02 =   0.000000   CDd03 =   0.000089   CDd04 =  -0.000000
 x' mom.  Cl'|   Cld01 =   0.000000   Cld02 =   0.010571   Cld03 =   0.000000   Cld04 =  -0.000084
 y  mom.  Cm |   Cmd01 =   0.000300   Cmd02 =   0.000000   Cmd03 =  -0.030467   Cmd04 =   0.000000
 z' mom.  Cn'|   Cnd01 =  -0.000000   Cnd02 =  -0.000063   Cnd03 =  -0.000000   Cnd04 =   0.000912
 Trefftz drag| CDffd01 =   0.000788 CDffd02 =  -0.000000 CDffd03 =   0.000075 CDffd04 =  -0.000000
 span eff.   |    ed01 =  -0.001008    ed02 =  -0.000000    ed03 =   0.010081    ed04 =   0.000000



                  twist        g01 
                  ----------------
 z' force CL |   CLg01 =   0.023614
 y  force CY |   CYg01 =   0.000000
 x  force CD |   CDg01 =   0.000334
 x' mom.  Cl'|   Clg01 =   0.000000
 y  mom.  Cm |   Cmg01 =   0.001903
 z' mom.  Cn'|   Cng01 =   0.000000
 Trefftz drag| CDffg01 =   0.000338
 span eff.   |    eg01 =   0.003030



 Neutral point  Xnp =   4.326165

 Clb Cnr / Clr Cnb  =   0.903389    (  > 1 if spirally stable )
