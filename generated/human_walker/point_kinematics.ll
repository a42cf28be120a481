; ModuleID = "mbs_human_walker_point_kinematics_89b26de9a70bc7e0"
target triple = "unknown-unknown-unknown"
target datalayout = ""

define void @"mbs_human_walker_point_kinematics_89b26de9a70bc7e0"(double* noalias %"q", double* noalias %"qd", double* noalias %"params", double* noalias %"P", double* noalias %"R", double* noalias %"V", double* noalias %"OM") noinline nounwind
{
entry:
  %".9" = getelementptr inbounds double, double* %"q", i64 2
  %".10" = load double, double* %".9"
  %"C_FB_R2" = call double @"llvm.cos.f64"(double %".10")
  %".12" = getelementptr inbounds double, double* %"qd", i64 0
  %"qd_FB_T1" = load double, double* %".12"
  %".14" = fmul double %"C_FB_R2", %"qd_FB_T1"
  %".15" = getelementptr inbounds double, double* %"q", i64 2
  %".16" = load double, double* %".15"
  %"S_FB_R2" = call double @"llvm.sin.f64"(double %".16")
  %".18" = getelementptr inbounds double, double* %"qd", i64 1
  %"qd_FB_T3" = load double, double* %".18"
  %".20" = fmul double %"S_FB_R2", %"qd_FB_T3"
  %"V_FB_R2_x" = fsub double %".14", %".20"
  %".22" = fmul double %"C_FB_R2", %"qd_FB_T3"
  %".23" = fmul double %"S_FB_R2", %"qd_FB_T1"
  %"V_FB_R2_z" = fadd double %".22", %".23"
  %".25" = fmul double %"C_FB_R2", %"V_FB_R2_x"
  %".26" = fmul double %"S_FB_R2", %"V_FB_R2_z"
  %"V_0" = fadd double %".25", %".26"
  %".28" = fmul double %"C_FB_R2", %"V_FB_R2_z"
  %".29" = fmul double %"S_FB_R2", %"V_FB_R2_x"
  %"V_2" = fsub double %".28", %".29"
  %".31" = getelementptr inbounds double, double* %"q", i64 0
  %"q_FB_T1" = load double, double* %".31"
  %".33" = getelementptr inbounds double, double* %"params", i64 96
  %"dpt_trunk_com_z" = load double, double* %".33"
  %".35" = fmul double %"S_FB_R2", %"dpt_trunk_com_z"
  %"PT_trunk_com_x" = fadd double %"q_FB_T1", %".35"
  %".37" = getelementptr inbounds double, double* %"q", i64 1
  %"q_FB_T3" = load double, double* %".37"
  %".39" = fmul double %"C_FB_R2", %"dpt_trunk_com_z"
  %"PT_trunk_com_z" = fadd double %"q_FB_T3", %".39"
  %".41" = getelementptr inbounds double, double* %"qd", i64 2
  %"qd_FB_R2" = load double, double* %".41"
  %"WD_trunk_com_x" = fmul double %"dpt_trunk_com_z", %"qd_FB_R2"
  %".44" = fadd double %"V_FB_R2_x", %"WD_trunk_com_x"
  %".45" = fmul double %"C_FB_R2", %".44"
  %".46" = fmul double %"S_FB_R2", %"V_FB_R2_z"
  %"V_0_2" = fadd double %".45", %".46"
  %".48" = fmul double %"C_FB_R2", %"V_FB_R2_z"
  %".49" = fadd double %"V_FB_R2_x", %"WD_trunk_com_x"
  %".50" = fmul double %"S_FB_R2", %".49"
  %"V_2_2" = fsub double %".48", %".50"
  %".52" = getelementptr inbounds double, double* %"params", i64 99
  %"dpt_head_z" = load double, double* %".52"
  %".54" = fmul double %"S_FB_R2", %"dpt_head_z"
  %"PT_head_x" = fadd double %"q_FB_T1", %".54"
  %".56" = fmul double %"C_FB_R2", %"dpt_head_z"
  %"PT_head_z" = fadd double %"q_FB_T3", %".56"
  %"WD_head_x" = fmul double %"dpt_head_z", %"qd_FB_R2"
  %".59" = fadd double %"V_FB_R2_x", %"WD_head_x"
  %".60" = fmul double %"C_FB_R2", %".59"
  %".61" = fmul double %"S_FB_R2", %"V_FB_R2_z"
  %"V_0_3" = fadd double %".60", %".61"
  %".63" = fmul double %"C_FB_R2", %"V_FB_R2_z"
  %".64" = fadd double %"V_FB_R2_x", %"WD_head_x"
  %".65" = fmul double %"S_FB_R2", %".64"
  %"V_2_3" = fsub double %".63", %".65"
  %".67" = getelementptr inbounds double, double* %"q", i64 3
  %".68" = load double, double* %".67"
  %"C_RHipSag" = call double @"llvm.cos.f64"(double %".68")
  %".70" = fmul double %"C_RHipSag", %"V_FB_R2_x"
  %".71" = getelementptr inbounds double, double* %"q", i64 3
  %".72" = load double, double* %".71"
  %"S_RHipSag" = call double @"llvm.sin.f64"(double %".72")
  %".74" = fmul double %"S_RHipSag", %"V_FB_R2_z"
  %"V_RHipSag_x" = fsub double %".70", %".74"
  %".76" = fmul double %"C_RHipSag", %"V_FB_R2_z"
  %".77" = fmul double %"S_RHipSag", %"V_FB_R2_x"
  %"V_RHipSag_z" = fadd double %".76", %".77"
  %".79" = fmul double %"C_FB_R2", %"C_RHipSag"
  %".80" = fmul double %"S_FB_R2", %"S_RHipSag"
  %"W_RHipSag_00" = fsub double %".79", %".80"
  %".82" = fmul double %"C_FB_R2", %"S_RHipSag"
  %".83" = fmul double %"C_RHipSag", %"S_FB_R2"
  %"W_RHipSag_02" = fadd double %".82", %".83"
  %".85" = fmul double %"V_RHipSag_x", %"W_RHipSag_00"
  %".86" = fmul double %"V_RHipSag_z", %"W_RHipSag_02"
  %"V_0_4" = fadd double %".85", %".86"
  %".88" = fsub double 0x8000000000000000, %"C_FB_R2"
  %".89" = fmul double %".88", %"S_RHipSag"
  %".90" = fmul double %"C_RHipSag", %"S_FB_R2"
  %"W_RHipSag_20" = fsub double %".89", %".90"
  %".92" = fmul double %"C_FB_R2", %"C_RHipSag"
  %".93" = fmul double %"S_FB_R2", %"S_RHipSag"
  %"W_RHipSag_22" = fsub double %".92", %".93"
  %".95" = fmul double %"V_RHipSag_x", %"W_RHipSag_20"
  %".96" = fmul double %"V_RHipSag_z", %"W_RHipSag_22"
  %"V_2_4" = fadd double %".95", %".96"
  %".98" = getelementptr inbounds double, double* %"qd", i64 3
  %"qd_RHipSag" = load double, double* %".98"
  %"OM_RHipSag_y" = fadd double %"qd_FB_R2", %"qd_RHipSag"
  %".101" = getelementptr inbounds double, double* %"params", i64 28
  %"d_r_shank_z" = load double, double* %".101"
  %".103" = fmul double %"W_RHipSag_02", %"d_r_shank_z"
  %"P_RKneeSag_x" = fadd double %"q_FB_T1", %".103"
  %".105" = fmul double %"W_RHipSag_22", %"d_r_shank_z"
  %"P_RKneeSag_z" = fadd double %"q_FB_T3", %".105"
  %".107" = getelementptr inbounds double, double* %"q", i64 4
  %".108" = load double, double* %".107"
  %"C_RKneeSag" = call double @"llvm.cos.f64"(double %".108")
  %".110" = fmul double %"OM_RHipSag_y", %"d_r_shank_z"
  %".111" = fadd double %"V_RHipSag_x", %".110"
  %".112" = fmul double %"C_RKneeSag", %".111"
  %".113" = getelementptr inbounds double, double* %"q", i64 4
  %".114" = load double, double* %".113"
  %"S_RKneeSag" = call double @"llvm.sin.f64"(double %".114")
  %".116" = fmul double %"S_RKneeSag", %"V_RHipSag_z"
  %"V_RKneeSag_x" = fsub double %".112", %".116"
  %".118" = fmul double %"C_RKneeSag", %"V_RHipSag_z"
  %".119" = fmul double %"OM_RHipSag_y", %"d_r_shank_z"
  %".120" = fadd double %"V_RHipSag_x", %".119"
  %".121" = fmul double %"S_RKneeSag", %".120"
  %"V_RKneeSag_z" = fadd double %".118", %".121"
  %".123" = fmul double %"C_RKneeSag", %"W_RHipSag_00"
  %".124" = fmul double %"S_RKneeSag", %"W_RHipSag_02"
  %"W_RKneeSag_00" = fsub double %".123", %".124"
  %".126" = fmul double %"C_RKneeSag", %"W_RHipSag_02"
  %".127" = fmul double %"S_RKneeSag", %"W_RHipSag_00"
  %"W_RKneeSag_02" = fadd double %".126", %".127"
  %".129" = fmul double %"V_RKneeSag_x", %"W_RKneeSag_00"
  %".130" = fmul double %"V_RKneeSag_z", %"W_RKneeSag_02"
  %"V_0_5" = fadd double %".129", %".130"
  %".132" = fmul double %"C_RKneeSag", %"W_RHipSag_20"
  %".133" = fmul double %"S_RKneeSag", %"W_RHipSag_22"
  %"W_RKneeSag_20" = fsub double %".132", %".133"
  %".135" = fmul double %"C_RKneeSag", %"W_RHipSag_22"
  %".136" = fmul double %"S_RKneeSag", %"W_RHipSag_20"
  %"W_RKneeSag_22" = fadd double %".135", %".136"
  %".138" = fmul double %"V_RKneeSag_x", %"W_RKneeSag_20"
  %".139" = fmul double %"V_RKneeSag_z", %"W_RKneeSag_22"
  %"V_2_5" = fadd double %".138", %".139"
  %".141" = getelementptr inbounds double, double* %"qd", i64 4
  %"qd_RKneeSag" = load double, double* %".141"
  %"OM_RKneeSag_y" = fadd double %"OM_RHipSag_y", %"qd_RKneeSag"
  %".144" = getelementptr inbounds double, double* %"params", i64 41
  %"d_r_foot_z" = load double, double* %".144"
  %".146" = fmul double %"W_RKneeSag_02", %"d_r_foot_z"
  %"P_RAnkSag_x" = fadd double %"P_RKneeSag_x", %".146"
  %".148" = fmul double %"W_RKneeSag_22", %"d_r_foot_z"
  %"P_RAnkSag_z" = fadd double %"P_RKneeSag_z", %".148"
  %".150" = getelementptr inbounds double, double* %"q", i64 5
  %".151" = load double, double* %".150"
  %"C_RAnkSag" = call double @"llvm.cos.f64"(double %".151")
  %".153" = fmul double %"OM_RKneeSag_y", %"d_r_foot_z"
  %".154" = fadd double %"V_RKneeSag_x", %".153"
  %".155" = fmul double %"C_RAnkSag", %".154"
  %".156" = getelementptr inbounds double, double* %"q", i64 5
  %".157" = load double, double* %".156"
  %"S_RAnkSag" = call double @"llvm.sin.f64"(double %".157")
  %".159" = fmul double %"S_RAnkSag", %"V_RKneeSag_z"
  %"V_RAnkSag_x" = fsub double %".155", %".159"
  %".161" = fmul double %"C_RAnkSag", %"V_RKneeSag_z"
  %".162" = fmul double %"OM_RKneeSag_y", %"d_r_foot_z"
  %".163" = fadd double %"V_RKneeSag_x", %".162"
  %".164" = fmul double %"S_RAnkSag", %".163"
  %"V_RAnkSag_z" = fadd double %".161", %".164"
  %".166" = fmul double %"C_RAnkSag", %"W_RKneeSag_00"
  %".167" = fmul double %"S_RAnkSag", %"W_RKneeSag_02"
  %"W_RAnkSag_00" = fsub double %".166", %".167"
  %".169" = fmul double %"C_RAnkSag", %"W_RKneeSag_02"
  %".170" = fmul double %"S_RAnkSag", %"W_RKneeSag_00"
  %"W_RAnkSag_02" = fadd double %".169", %".170"
  %".172" = fmul double %"V_RAnkSag_x", %"W_RAnkSag_00"
  %".173" = fmul double %"V_RAnkSag_z", %"W_RAnkSag_02"
  %"V_0_6" = fadd double %".172", %".173"
  %".175" = fmul double %"C_RAnkSag", %"W_RKneeSag_20"
  %".176" = fmul double %"S_RAnkSag", %"W_RKneeSag_22"
  %"W_RAnkSag_20" = fsub double %".175", %".176"
  %".178" = fmul double %"C_RAnkSag", %"W_RKneeSag_22"
  %".179" = fmul double %"S_RAnkSag", %"W_RKneeSag_20"
  %"W_RAnkSag_22" = fadd double %".178", %".179"
  %".181" = fmul double %"V_RAnkSag_x", %"W_RAnkSag_20"
  %".182" = fmul double %"V_RAnkSag_z", %"W_RAnkSag_22"
  %"V_2_6" = fadd double %".181", %".182"
  %".184" = getelementptr inbounds double, double* %"qd", i64 5
  %"qd_RAnkSag" = load double, double* %".184"
  %"OM_RAnkSag_y" = fadd double %"OM_RKneeSag_y", %"qd_RAnkSag"
  %".187" = getelementptr inbounds double, double* %"params", i64 109
  %"dpt_r_heel_x" = load double, double* %".187"
  %".189" = fmul double %"W_RAnkSag_00", %"dpt_r_heel_x"
  %"PT_r_heel_x" = fadd double %"P_RAnkSag_x", %".189"
  %".191" = fmul double %"W_RAnkSag_20", %"dpt_r_heel_x"
  %"PT_r_heel_z" = fadd double %"P_RAnkSag_z", %".191"
  %".193" = fsub double 0x8000000000000000, %"OM_RAnkSag_y"
  %"WD_r_heel_z" = fmul double %".193", %"dpt_r_heel_x"
  %".195" = fmul double %"V_RAnkSag_x", %"W_RAnkSag_00"
  %".196" = fadd double %"V_RAnkSag_z", %"WD_r_heel_z"
  %".197" = fmul double %"W_RAnkSag_02", %".196"
  %"V_0_7" = fadd double %".195", %".197"
  %".199" = fmul double %"V_RAnkSag_x", %"W_RAnkSag_20"
  %".200" = fadd double %"V_RAnkSag_z", %"WD_r_heel_z"
  %".201" = fmul double %"W_RAnkSag_22", %".200"
  %"V_2_7" = fadd double %".199", %".201"
  %".203" = getelementptr inbounds double, double* %"params", i64 112
  %"dpt_r_ball_x" = load double, double* %".203"
  %".205" = fmul double %"W_RAnkSag_00", %"dpt_r_ball_x"
  %"PT_r_ball_x" = fadd double %"P_RAnkSag_x", %".205"
  %".207" = fmul double %"W_RAnkSag_20", %"dpt_r_ball_x"
  %"PT_r_ball_z" = fadd double %"P_RAnkSag_z", %".207"
  %".209" = fsub double 0x8000000000000000, %"OM_RAnkSag_y"
  %"WD_r_ball_z" = fmul double %".209", %"dpt_r_ball_x"
  %".211" = fmul double %"V_RAnkSag_x", %"W_RAnkSag_00"
  %".212" = fadd double %"V_RAnkSag_z", %"WD_r_ball_z"
  %".213" = fmul double %"W_RAnkSag_02", %".212"
  %"V_0_8" = fadd double %".211", %".213"
  %".215" = fmul double %"V_RAnkSag_x", %"W_RAnkSag_20"
  %".216" = fadd double %"V_RAnkSag_z", %"WD_r_ball_z"
  %".217" = fmul double %"W_RAnkSag_22", %".216"
  %"V_2_8" = fadd double %".215", %".217"
  %".219" = getelementptr inbounds double, double* %"params", i64 115
  %"dpt_r_sole_x" = load double, double* %".219"
  %".221" = fmul double %"W_RAnkSag_00", %"dpt_r_sole_x"
  %"PT_r_sole_x" = fadd double %"P_RAnkSag_x", %".221"
  %".223" = fmul double %"W_RAnkSag_20", %"dpt_r_sole_x"
  %"PT_r_sole_z" = fadd double %"P_RAnkSag_z", %".223"
  %".225" = fsub double 0x8000000000000000, %"OM_RAnkSag_y"
  %"WD_r_sole_z" = fmul double %".225", %"dpt_r_sole_x"
  %".227" = fmul double %"V_RAnkSag_x", %"W_RAnkSag_00"
  %".228" = fadd double %"V_RAnkSag_z", %"WD_r_sole_z"
  %".229" = fmul double %"W_RAnkSag_02", %".228"
  %"V_0_9" = fadd double %".227", %".229"
  %".231" = fmul double %"V_RAnkSag_x", %"W_RAnkSag_20"
  %".232" = fadd double %"V_RAnkSag_z", %"WD_r_sole_z"
  %".233" = fmul double %"W_RAnkSag_22", %".232"
  %"V_2_9" = fadd double %".231", %".233"
  %".235" = getelementptr inbounds double, double* %"q", i64 6
  %".236" = load double, double* %".235"
  %"C_LHipSag" = call double @"llvm.cos.f64"(double %".236")
  %".238" = fmul double %"C_LHipSag", %"V_FB_R2_x"
  %".239" = getelementptr inbounds double, double* %"q", i64 6
  %".240" = load double, double* %".239"
  %"S_LHipSag" = call double @"llvm.sin.f64"(double %".240")
  %".242" = fmul double %"S_LHipSag", %"V_FB_R2_z"
  %"V_LHipSag_x" = fsub double %".238", %".242"
  %".244" = fmul double %"C_LHipSag", %"V_FB_R2_z"
  %".245" = fmul double %"S_LHipSag", %"V_FB_R2_x"
  %"V_LHipSag_z" = fadd double %".244", %".245"
  %".247" = fmul double %"C_FB_R2", %"C_LHipSag"
  %".248" = fmul double %"S_FB_R2", %"S_LHipSag"
  %"W_LHipSag_00" = fsub double %".247", %".248"
  %".250" = fmul double %"C_FB_R2", %"S_LHipSag"
  %".251" = fmul double %"C_LHipSag", %"S_FB_R2"
  %"W_LHipSag_02" = fadd double %".250", %".251"
  %".253" = fmul double %"V_LHipSag_x", %"W_LHipSag_00"
  %".254" = fmul double %"V_LHipSag_z", %"W_LHipSag_02"
  %"V_0_10" = fadd double %".253", %".254"
  %".256" = fsub double 0x8000000000000000, %"C_FB_R2"
  %".257" = fmul double %".256", %"S_LHipSag"
  %".258" = fmul double %"C_LHipSag", %"S_FB_R2"
  %"W_LHipSag_20" = fsub double %".257", %".258"
  %".260" = fmul double %"C_FB_R2", %"C_LHipSag"
  %".261" = fmul double %"S_FB_R2", %"S_LHipSag"
  %"W_LHipSag_22" = fsub double %".260", %".261"
  %".263" = fmul double %"V_LHipSag_x", %"W_LHipSag_20"
  %".264" = fmul double %"V_LHipSag_z", %"W_LHipSag_22"
  %"V_2_10" = fadd double %".263", %".264"
  %".266" = getelementptr inbounds double, double* %"qd", i64 6
  %"qd_LHipSag" = load double, double* %".266"
  %"OM_LHipSag_y" = fadd double %"qd_FB_R2", %"qd_LHipSag"
  %".269" = getelementptr inbounds double, double* %"params", i64 67
  %"d_l_shank_z" = load double, double* %".269"
  %".271" = fmul double %"W_LHipSag_02", %"d_l_shank_z"
  %"P_LKneeSag_x" = fadd double %"q_FB_T1", %".271"
  %".273" = fmul double %"W_LHipSag_22", %"d_l_shank_z"
  %"P_LKneeSag_z" = fadd double %"q_FB_T3", %".273"
  %".275" = getelementptr inbounds double, double* %"q", i64 7
  %".276" = load double, double* %".275"
  %"C_LKneeSag" = call double @"llvm.cos.f64"(double %".276")
  %".278" = fmul double %"OM_LHipSag_y", %"d_l_shank_z"
  %".279" = fadd double %"V_LHipSag_x", %".278"
  %".280" = fmul double %"C_LKneeSag", %".279"
  %".281" = getelementptr inbounds double, double* %"q", i64 7
  %".282" = load double, double* %".281"
  %"S_LKneeSag" = call double @"llvm.sin.f64"(double %".282")
  %".284" = fmul double %"S_LKneeSag", %"V_LHipSag_z"
  %"V_LKneeSag_x" = fsub double %".280", %".284"
  %".286" = fmul double %"C_LKneeSag", %"V_LHipSag_z"
  %".287" = fmul double %"OM_LHipSag_y", %"d_l_shank_z"
  %".288" = fadd double %"V_LHipSag_x", %".287"
  %".289" = fmul double %"S_LKneeSag", %".288"
  %"V_LKneeSag_z" = fadd double %".286", %".289"
  %".291" = fmul double %"C_LKneeSag", %"W_LHipSag_00"
  %".292" = fmul double %"S_LKneeSag", %"W_LHipSag_02"
  %"W_LKneeSag_00" = fsub double %".291", %".292"
  %".294" = fmul double %"C_LKneeSag", %"W_LHipSag_02"
  %".295" = fmul double %"S_LKneeSag", %"W_LHipSag_00"
  %"W_LKneeSag_02" = fadd double %".294", %".295"
  %".297" = fmul double %"V_LKneeSag_x", %"W_LKneeSag_00"
  %".298" = fmul double %"V_LKneeSag_z", %"W_LKneeSag_02"
  %"V_0_11" = fadd double %".297", %".298"
  %".300" = fmul double %"C_LKneeSag", %"W_LHipSag_20"
  %".301" = fmul double %"S_LKneeSag", %"W_LHipSag_22"
  %"W_LKneeSag_20" = fsub double %".300", %".301"
  %".303" = fmul double %"C_LKneeSag", %"W_LHipSag_22"
  %".304" = fmul double %"S_LKneeSag", %"W_LHipSag_20"
  %"W_LKneeSag_22" = fadd double %".303", %".304"
  %".306" = fmul double %"V_LKneeSag_x", %"W_LKneeSag_20"
  %".307" = fmul double %"V_LKneeSag_z", %"W_LKneeSag_22"
  %"V_2_11" = fadd double %".306", %".307"
  %".309" = getelementptr inbounds double, double* %"qd", i64 7
  %"qd_LKneeSag" = load double, double* %".309"
  %"OM_LKneeSag_y" = fadd double %"OM_LHipSag_y", %"qd_LKneeSag"
  %".312" = getelementptr inbounds double, double* %"params", i64 80
  %"d_l_foot_z" = load double, double* %".312"
  %".314" = fmul double %"W_LKneeSag_02", %"d_l_foot_z"
  %"P_LAnkSag_x" = fadd double %"P_LKneeSag_x", %".314"
  %".316" = fmul double %"W_LKneeSag_22", %"d_l_foot_z"
  %"P_LAnkSag_z" = fadd double %"P_LKneeSag_z", %".316"
  %".318" = getelementptr inbounds double, double* %"q", i64 8
  %".319" = load double, double* %".318"
  %"C_LAnkSag" = call double @"llvm.cos.f64"(double %".319")
  %".321" = fmul double %"OM_LKneeSag_y", %"d_l_foot_z"
  %".322" = fadd double %"V_LKneeSag_x", %".321"
  %".323" = fmul double %"C_LAnkSag", %".322"
  %".324" = getelementptr inbounds double, double* %"q", i64 8
  %".325" = load double, double* %".324"
  %"S_LAnkSag" = call double @"llvm.sin.f64"(double %".325")
  %".327" = fmul double %"S_LAnkSag", %"V_LKneeSag_z"
  %"V_LAnkSag_x" = fsub double %".323", %".327"
  %".329" = fmul double %"C_LAnkSag", %"V_LKneeSag_z"
  %".330" = fmul double %"OM_LKneeSag_y", %"d_l_foot_z"
  %".331" = fadd double %"V_LKneeSag_x", %".330"
  %".332" = fmul double %"S_LAnkSag", %".331"
  %"V_LAnkSag_z" = fadd double %".329", %".332"
  %".334" = fmul double %"C_LAnkSag", %"W_LKneeSag_00"
  %".335" = fmul double %"S_LAnkSag", %"W_LKneeSag_02"
  %"W_LAnkSag_00" = fsub double %".334", %".335"
  %".337" = fmul double %"C_LAnkSag", %"W_LKneeSag_02"
  %".338" = fmul double %"S_LAnkSag", %"W_LKneeSag_00"
  %"W_LAnkSag_02" = fadd double %".337", %".338"
  %".340" = fmul double %"V_LAnkSag_x", %"W_LAnkSag_00"
  %".341" = fmul double %"V_LAnkSag_z", %"W_LAnkSag_02"
  %"V_0_12" = fadd double %".340", %".341"
  %".343" = fmul double %"C_LAnkSag", %"W_LKneeSag_20"
  %".344" = fmul double %"S_LAnkSag", %"W_LKneeSag_22"
  %"W_LAnkSag_20" = fsub double %".343", %".344"
  %".346" = fmul double %"C_LAnkSag", %"W_LKneeSag_22"
  %".347" = fmul double %"S_LAnkSag", %"W_LKneeSag_20"
  %"W_LAnkSag_22" = fadd double %".346", %".347"
  %".349" = fmul double %"V_LAnkSag_x", %"W_LAnkSag_20"
  %".350" = fmul double %"V_LAnkSag_z", %"W_LAnkSag_22"
  %"V_2_12" = fadd double %".349", %".350"
  %".352" = getelementptr inbounds double, double* %"qd", i64 8
  %"qd_LAnkSag" = load double, double* %".352"
  %"OM_LAnkSag_y" = fadd double %"OM_LKneeSag_y", %"qd_LAnkSag"
  %".355" = getelementptr inbounds double, double* %"params", i64 127
  %"dpt_l_heel_x" = load double, double* %".355"
  %".357" = fmul double %"W_LAnkSag_00", %"dpt_l_heel_x"
  %"PT_l_heel_x" = fadd double %"P_LAnkSag_x", %".357"
  %".359" = fmul double %"W_LAnkSag_20", %"dpt_l_heel_x"
  %"PT_l_heel_z" = fadd double %"P_LAnkSag_z", %".359"
  %".361" = fsub double 0x8000000000000000, %"OM_LAnkSag_y"
  %"WD_l_heel_z" = fmul double %".361", %"dpt_l_heel_x"
  %".363" = fmul double %"V_LAnkSag_x", %"W_LAnkSag_00"
  %".364" = fadd double %"V_LAnkSag_z", %"WD_l_heel_z"
  %".365" = fmul double %"W_LAnkSag_02", %".364"
  %"V_0_13" = fadd double %".363", %".365"
  %".367" = fmul double %"V_LAnkSag_x", %"W_LAnkSag_20"
  %".368" = fadd double %"V_LAnkSag_z", %"WD_l_heel_z"
  %".369" = fmul double %"W_LAnkSag_22", %".368"
  %"V_2_13" = fadd double %".367", %".369"
  %".371" = getelementptr inbounds double, double* %"params", i64 130
  %"dpt_l_ball_x" = load double, double* %".371"
  %".373" = fmul double %"W_LAnkSag_00", %"dpt_l_ball_x"
  %"PT_l_ball_x" = fadd double %"P_LAnkSag_x", %".373"
  %".375" = fmul double %"W_LAnkSag_20", %"dpt_l_ball_x"
  %"PT_l_ball_z" = fadd double %"P_LAnkSag_z", %".375"
  %".377" = fsub double 0x8000000000000000, %"OM_LAnkSag_y"
  %"WD_l_ball_z" = fmul double %".377", %"dpt_l_ball_x"
  %".379" = fmul double %"V_LAnkSag_x", %"W_LAnkSag_00"
  %".380" = fadd double %"V_LAnkSag_z", %"WD_l_ball_z"
  %".381" = fmul double %"W_LAnkSag_02", %".380"
  %"V_0_14" = fadd double %".379", %".381"
  %".383" = fmul double %"V_LAnkSag_x", %"W_LAnkSag_20"
  %".384" = fadd double %"V_LAnkSag_z", %"WD_l_ball_z"
  %".385" = fmul double %"W_LAnkSag_22", %".384"
  %"V_2_14" = fadd double %".383", %".385"
  %".387" = getelementptr inbounds double, double* %"params", i64 133
  %"dpt_l_sole_x" = load double, double* %".387"
  %".389" = fmul double %"W_LAnkSag_00", %"dpt_l_sole_x"
  %"PT_l_sole_x" = fadd double %"P_LAnkSag_x", %".389"
  %".391" = fmul double %"W_LAnkSag_20", %"dpt_l_sole_x"
  %"PT_l_sole_z" = fadd double %"P_LAnkSag_z", %".391"
  %".393" = fsub double 0x8000000000000000, %"OM_LAnkSag_y"
  %"WD_l_sole_z" = fmul double %".393", %"dpt_l_sole_x"
  %".395" = fmul double %"V_LAnkSag_x", %"W_LAnkSag_00"
  %".396" = fadd double %"V_LAnkSag_z", %"WD_l_sole_z"
  %".397" = fmul double %"W_LAnkSag_02", %".396"
  %"V_0_15" = fadd double %".395", %".397"
  %".399" = fmul double %"V_LAnkSag_x", %"W_LAnkSag_20"
  %".400" = fadd double %"V_LAnkSag_z", %"WD_l_sole_z"
  %".401" = fmul double %"W_LAnkSag_22", %".400"
  %"V_2_15" = fadd double %".399", %".401"
  %".403" = fsub double 0x8000000000000000, %"S_FB_R2"
  %".404" = fsub double 0x8000000000000000, %"S_FB_R2"
  %".405" = fsub double 0x8000000000000000, %"S_FB_R2"
  %".406" = getelementptr inbounds double, double* %"params", i64 14
  %"d_r_thigh_y" = load double, double* %".406"
  %".408" = getelementptr inbounds double, double* %"params", i64 53
  %"d_l_thigh_y" = load double, double* %".408"
  %".410" = getelementptr inbounds double, double* %"P", i64 0
  store double %"q_FB_T1", double* %".410"
  %".412" = getelementptr inbounds double, double* %"P", i64 1
  store double              0x0, double* %".412"
  %".414" = getelementptr inbounds double, double* %"P", i64 2
  store double %"q_FB_T3", double* %".414"
  %".416" = getelementptr inbounds double, double* %"V", i64 0
  store double %"V_0", double* %".416"
  %".418" = getelementptr inbounds double, double* %"V", i64 1
  store double              0x0, double* %".418"
  %".420" = getelementptr inbounds double, double* %"V", i64 2
  store double %"V_2", double* %".420"
  %".422" = getelementptr inbounds double, double* %"OM", i64 0
  store double              0x0, double* %".422"
  %".424" = getelementptr inbounds double, double* %"OM", i64 1
  store double %"qd_FB_R2", double* %".424"
  %".426" = getelementptr inbounds double, double* %"OM", i64 2
  store double              0x0, double* %".426"
  %".428" = getelementptr inbounds double, double* %"R", i64 0
  store double %"C_FB_R2", double* %".428"
  %".430" = getelementptr inbounds double, double* %"R", i64 1
  store double              0x0, double* %".430"
  %".432" = getelementptr inbounds double, double* %"R", i64 2
  store double %"S_FB_R2", double* %".432"
  %".434" = getelementptr inbounds double, double* %"R", i64 3
  store double              0x0, double* %".434"
  %".436" = getelementptr inbounds double, double* %"R", i64 4
  store double 0x3ff0000000000000, double* %".436"
  %".438" = getelementptr inbounds double, double* %"R", i64 5
  store double              0x0, double* %".438"
  %".440" = getelementptr inbounds double, double* %"R", i64 6
  store double %".403", double* %".440"
  %".442" = getelementptr inbounds double, double* %"R", i64 7
  store double              0x0, double* %".442"
  %".444" = getelementptr inbounds double, double* %"R", i64 8
  store double %"C_FB_R2", double* %".444"
  %".446" = getelementptr inbounds double, double* %"P", i64 3
  store double %"PT_trunk_com_x", double* %".446"
  %".448" = getelementptr inbounds double, double* %"P", i64 4
  store double              0x0, double* %".448"
  %".450" = getelementptr inbounds double, double* %"P", i64 5
  store double %"PT_trunk_com_z", double* %".450"
  %".452" = getelementptr inbounds double, double* %"V", i64 3
  store double %"V_0_2", double* %".452"
  %".454" = getelementptr inbounds double, double* %"V", i64 4
  store double              0x0, double* %".454"
  %".456" = getelementptr inbounds double, double* %"V", i64 5
  store double %"V_2_2", double* %".456"
  %".458" = getelementptr inbounds double, double* %"OM", i64 3
  store double              0x0, double* %".458"
  %".460" = getelementptr inbounds double, double* %"OM", i64 4
  store double %"qd_FB_R2", double* %".460"
  %".462" = getelementptr inbounds double, double* %"OM", i64 5
  store double              0x0, double* %".462"
  %".464" = getelementptr inbounds double, double* %"R", i64 9
  store double %"C_FB_R2", double* %".464"
  %".466" = getelementptr inbounds double, double* %"R", i64 10
  store double              0x0, double* %".466"
  %".468" = getelementptr inbounds double, double* %"R", i64 11
  store double %"S_FB_R2", double* %".468"
  %".470" = getelementptr inbounds double, double* %"R", i64 12
  store double              0x0, double* %".470"
  %".472" = getelementptr inbounds double, double* %"R", i64 13
  store double 0x3ff0000000000000, double* %".472"
  %".474" = getelementptr inbounds double, double* %"R", i64 14
  store double              0x0, double* %".474"
  %".476" = getelementptr inbounds double, double* %"R", i64 15
  store double %".404", double* %".476"
  %".478" = getelementptr inbounds double, double* %"R", i64 16
  store double              0x0, double* %".478"
  %".480" = getelementptr inbounds double, double* %"R", i64 17
  store double %"C_FB_R2", double* %".480"
  %".482" = getelementptr inbounds double, double* %"P", i64 6
  store double %"PT_head_x", double* %".482"
  %".484" = getelementptr inbounds double, double* %"P", i64 7
  store double              0x0, double* %".484"
  %".486" = getelementptr inbounds double, double* %"P", i64 8
  store double %"PT_head_z", double* %".486"
  %".488" = getelementptr inbounds double, double* %"V", i64 6
  store double %"V_0_3", double* %".488"
  %".490" = getelementptr inbounds double, double* %"V", i64 7
  store double              0x0, double* %".490"
  %".492" = getelementptr inbounds double, double* %"V", i64 8
  store double %"V_2_3", double* %".492"
  %".494" = getelementptr inbounds double, double* %"OM", i64 6
  store double              0x0, double* %".494"
  %".496" = getelementptr inbounds double, double* %"OM", i64 7
  store double %"qd_FB_R2", double* %".496"
  %".498" = getelementptr inbounds double, double* %"OM", i64 8
  store double              0x0, double* %".498"
  %".500" = getelementptr inbounds double, double* %"R", i64 18
  store double %"C_FB_R2", double* %".500"
  %".502" = getelementptr inbounds double, double* %"R", i64 19
  store double              0x0, double* %".502"
  %".504" = getelementptr inbounds double, double* %"R", i64 20
  store double %"S_FB_R2", double* %".504"
  %".506" = getelementptr inbounds double, double* %"R", i64 21
  store double              0x0, double* %".506"
  %".508" = getelementptr inbounds double, double* %"R", i64 22
  store double 0x3ff0000000000000, double* %".508"
  %".510" = getelementptr inbounds double, double* %"R", i64 23
  store double              0x0, double* %".510"
  %".512" = getelementptr inbounds double, double* %"R", i64 24
  store double %".405", double* %".512"
  %".514" = getelementptr inbounds double, double* %"R", i64 25
  store double              0x0, double* %".514"
  %".516" = getelementptr inbounds double, double* %"R", i64 26
  store double %"C_FB_R2", double* %".516"
  %".518" = getelementptr inbounds double, double* %"P", i64 9
  store double %"q_FB_T1", double* %".518"
  %".520" = getelementptr inbounds double, double* %"P", i64 10
  store double %"d_r_thigh_y", double* %".520"
  %".522" = getelementptr inbounds double, double* %"P", i64 11
  store double %"q_FB_T3", double* %".522"
  %".524" = getelementptr inbounds double, double* %"V", i64 9
  store double %"V_0_4", double* %".524"
  %".526" = getelementptr inbounds double, double* %"V", i64 10
  store double              0x0, double* %".526"
  %".528" = getelementptr inbounds double, double* %"V", i64 11
  store double %"V_2_4", double* %".528"
  %".530" = getelementptr inbounds double, double* %"OM", i64 9
  store double              0x0, double* %".530"
  %".532" = getelementptr inbounds double, double* %"OM", i64 10
  store double %"OM_RHipSag_y", double* %".532"
  %".534" = getelementptr inbounds double, double* %"OM", i64 11
  store double              0x0, double* %".534"
  %".536" = getelementptr inbounds double, double* %"R", i64 27
  store double %"W_RHipSag_00", double* %".536"
  %".538" = getelementptr inbounds double, double* %"R", i64 28
  store double              0x0, double* %".538"
  %".540" = getelementptr inbounds double, double* %"R", i64 29
  store double %"W_RHipSag_02", double* %".540"
  %".542" = getelementptr inbounds double, double* %"R", i64 30
  store double              0x0, double* %".542"
  %".544" = getelementptr inbounds double, double* %"R", i64 31
  store double 0x3ff0000000000000, double* %".544"
  %".546" = getelementptr inbounds double, double* %"R", i64 32
  store double              0x0, double* %".546"
  %".548" = getelementptr inbounds double, double* %"R", i64 33
  store double %"W_RHipSag_20", double* %".548"
  %".550" = getelementptr inbounds double, double* %"R", i64 34
  store double              0x0, double* %".550"
  %".552" = getelementptr inbounds double, double* %"R", i64 35
  store double %"W_RHipSag_22", double* %".552"
  %".554" = getelementptr inbounds double, double* %"P", i64 12
  store double %"P_RKneeSag_x", double* %".554"
  %".556" = getelementptr inbounds double, double* %"P", i64 13
  store double %"d_r_thigh_y", double* %".556"
  %".558" = getelementptr inbounds double, double* %"P", i64 14
  store double %"P_RKneeSag_z", double* %".558"
  %".560" = getelementptr inbounds double, double* %"V", i64 12
  store double %"V_0_5", double* %".560"
  %".562" = getelementptr inbounds double, double* %"V", i64 13
  store double              0x0, double* %".562"
  %".564" = getelementptr inbounds double, double* %"V", i64 14
  store double %"V_2_5", double* %".564"
  %".566" = getelementptr inbounds double, double* %"OM", i64 12
  store double              0x0, double* %".566"
  %".568" = getelementptr inbounds double, double* %"OM", i64 13
  store double %"OM_RKneeSag_y", double* %".568"
  %".570" = getelementptr inbounds double, double* %"OM", i64 14
  store double              0x0, double* %".570"
  %".572" = getelementptr inbounds double, double* %"R", i64 36
  store double %"W_RKneeSag_00", double* %".572"
  %".574" = getelementptr inbounds double, double* %"R", i64 37
  store double              0x0, double* %".574"
  %".576" = getelementptr inbounds double, double* %"R", i64 38
  store double %"W_RKneeSag_02", double* %".576"
  %".578" = getelementptr inbounds double, double* %"R", i64 39
  store double              0x0, double* %".578"
  %".580" = getelementptr inbounds double, double* %"R", i64 40
  store double 0x3ff0000000000000, double* %".580"
  %".582" = getelementptr inbounds double, double* %"R", i64 41
  store double              0x0, double* %".582"
  %".584" = getelementptr inbounds double, double* %"R", i64 42
  store double %"W_RKneeSag_20", double* %".584"
  %".586" = getelementptr inbounds double, double* %"R", i64 43
  store double              0x0, double* %".586"
  %".588" = getelementptr inbounds double, double* %"R", i64 44
  store double %"W_RKneeSag_22", double* %".588"
  %".590" = getelementptr inbounds double, double* %"P", i64 15
  store double %"P_RAnkSag_x", double* %".590"
  %".592" = getelementptr inbounds double, double* %"P", i64 16
  store double %"d_r_thigh_y", double* %".592"
  %".594" = getelementptr inbounds double, double* %"P", i64 17
  store double %"P_RAnkSag_z", double* %".594"
  %".596" = getelementptr inbounds double, double* %"V", i64 15
  store double %"V_0_6", double* %".596"
  %".598" = getelementptr inbounds double, double* %"V", i64 16
  store double              0x0, double* %".598"
  %".600" = getelementptr inbounds double, double* %"V", i64 17
  store double %"V_2_6", double* %".600"
  %".602" = getelementptr inbounds double, double* %"OM", i64 15
  store double              0x0, double* %".602"
  %".604" = getelementptr inbounds double, double* %"OM", i64 16
  store double %"OM_RAnkSag_y", double* %".604"
  %".606" = getelementptr inbounds double, double* %"OM", i64 17
  store double              0x0, double* %".606"
  %".608" = getelementptr inbounds double, double* %"R", i64 45
  store double %"W_RAnkSag_00", double* %".608"
  %".610" = getelementptr inbounds double, double* %"R", i64 46
  store double              0x0, double* %".610"
  %".612" = getelementptr inbounds double, double* %"R", i64 47
  store double %"W_RAnkSag_02", double* %".612"
  %".614" = getelementptr inbounds double, double* %"R", i64 48
  store double              0x0, double* %".614"
  %".616" = getelementptr inbounds double, double* %"R", i64 49
  store double 0x3ff0000000000000, double* %".616"
  %".618" = getelementptr inbounds double, double* %"R", i64 50
  store double              0x0, double* %".618"
  %".620" = getelementptr inbounds double, double* %"R", i64 51
  store double %"W_RAnkSag_20", double* %".620"
  %".622" = getelementptr inbounds double, double* %"R", i64 52
  store double              0x0, double* %".622"
  %".624" = getelementptr inbounds double, double* %"R", i64 53
  store double %"W_RAnkSag_22", double* %".624"
  %".626" = getelementptr inbounds double, double* %"P", i64 18
  store double %"PT_r_heel_x", double* %".626"
  %".628" = getelementptr inbounds double, double* %"P", i64 19
  store double %"d_r_thigh_y", double* %".628"
  %".630" = getelementptr inbounds double, double* %"P", i64 20
  store double %"PT_r_heel_z", double* %".630"
  %".632" = getelementptr inbounds double, double* %"V", i64 18
  store double %"V_0_7", double* %".632"
  %".634" = getelementptr inbounds double, double* %"V", i64 19
  store double              0x0, double* %".634"
  %".636" = getelementptr inbounds double, double* %"V", i64 20
  store double %"V_2_7", double* %".636"
  %".638" = getelementptr inbounds double, double* %"OM", i64 18
  store double              0x0, double* %".638"
  %".640" = getelementptr inbounds double, double* %"OM", i64 19
  store double %"OM_RAnkSag_y", double* %".640"
  %".642" = getelementptr inbounds double, double* %"OM", i64 20
  store double              0x0, double* %".642"
  %".644" = getelementptr inbounds double, double* %"R", i64 54
  store double %"W_RAnkSag_00", double* %".644"
  %".646" = getelementptr inbounds double, double* %"R", i64 55
  store double              0x0, double* %".646"
  %".648" = getelementptr inbounds double, double* %"R", i64 56
  store double %"W_RAnkSag_02", double* %".648"
  %".650" = getelementptr inbounds double, double* %"R", i64 57
  store double              0x0, double* %".650"
  %".652" = getelementptr inbounds double, double* %"R", i64 58
  store double 0x3ff0000000000000, double* %".652"
  %".654" = getelementptr inbounds double, double* %"R", i64 59
  store double              0x0, double* %".654"
  %".656" = getelementptr inbounds double, double* %"R", i64 60
  store double %"W_RAnkSag_20", double* %".656"
  %".658" = getelementptr inbounds double, double* %"R", i64 61
  store double              0x0, double* %".658"
  %".660" = getelementptr inbounds double, double* %"R", i64 62
  store double %"W_RAnkSag_22", double* %".660"
  %".662" = getelementptr inbounds double, double* %"P", i64 21
  store double %"PT_r_ball_x", double* %".662"
  %".664" = getelementptr inbounds double, double* %"P", i64 22
  store double %"d_r_thigh_y", double* %".664"
  %".666" = getelementptr inbounds double, double* %"P", i64 23
  store double %"PT_r_ball_z", double* %".666"
  %".668" = getelementptr inbounds double, double* %"V", i64 21
  store double %"V_0_8", double* %".668"
  %".670" = getelementptr inbounds double, double* %"V", i64 22
  store double              0x0, double* %".670"
  %".672" = getelementptr inbounds double, double* %"V", i64 23
  store double %"V_2_8", double* %".672"
  %".674" = getelementptr inbounds double, double* %"OM", i64 21
  store double              0x0, double* %".674"
  %".676" = getelementptr inbounds double, double* %"OM", i64 22
  store double %"OM_RAnkSag_y", double* %".676"
  %".678" = getelementptr inbounds double, double* %"OM", i64 23
  store double              0x0, double* %".678"
  %".680" = getelementptr inbounds double, double* %"R", i64 63
  store double %"W_RAnkSag_00", double* %".680"
  %".682" = getelementptr inbounds double, double* %"R", i64 64
  store double              0x0, double* %".682"
  %".684" = getelementptr inbounds double, double* %"R", i64 65
  store double %"W_RAnkSag_02", double* %".684"
  %".686" = getelementptr inbounds double, double* %"R", i64 66
  store double              0x0, double* %".686"
  %".688" = getelementptr inbounds double, double* %"R", i64 67
  store double 0x3ff0000000000000, double* %".688"
  %".690" = getelementptr inbounds double, double* %"R", i64 68
  store double              0x0, double* %".690"
  %".692" = getelementptr inbounds double, double* %"R", i64 69
  store double %"W_RAnkSag_20", double* %".692"
  %".694" = getelementptr inbounds double, double* %"R", i64 70
  store double              0x0, double* %".694"
  %".696" = getelementptr inbounds double, double* %"R", i64 71
  store double %"W_RAnkSag_22", double* %".696"
  %".698" = getelementptr inbounds double, double* %"P", i64 24
  store double %"PT_r_sole_x", double* %".698"
  %".700" = getelementptr inbounds double, double* %"P", i64 25
  store double %"d_r_thigh_y", double* %".700"
  %".702" = getelementptr inbounds double, double* %"P", i64 26
  store double %"PT_r_sole_z", double* %".702"
  %".704" = getelementptr inbounds double, double* %"V", i64 24
  store double %"V_0_9", double* %".704"
  %".706" = getelementptr inbounds double, double* %"V", i64 25
  store double              0x0, double* %".706"
  %".708" = getelementptr inbounds double, double* %"V", i64 26
  store double %"V_2_9", double* %".708"
  %".710" = getelementptr inbounds double, double* %"OM", i64 24
  store double              0x0, double* %".710"
  %".712" = getelementptr inbounds double, double* %"OM", i64 25
  store double %"OM_RAnkSag_y", double* %".712"
  %".714" = getelementptr inbounds double, double* %"OM", i64 26
  store double              0x0, double* %".714"
  %".716" = getelementptr inbounds double, double* %"R", i64 72
  store double %"W_RAnkSag_00", double* %".716"
  %".718" = getelementptr inbounds double, double* %"R", i64 73
  store double              0x0, double* %".718"
  %".720" = getelementptr inbounds double, double* %"R", i64 74
  store double %"W_RAnkSag_02", double* %".720"
  %".722" = getelementptr inbounds double, double* %"R", i64 75
  store double              0x0, double* %".722"
  %".724" = getelementptr inbounds double, double* %"R", i64 76
  store double 0x3ff0000000000000, double* %".724"
  %".726" = getelementptr inbounds double, double* %"R", i64 77
  store double              0x0, double* %".726"
  %".728" = getelementptr inbounds double, double* %"R", i64 78
  store double %"W_RAnkSag_20", double* %".728"
  %".730" = getelementptr inbounds double, double* %"R", i64 79
  store double              0x0, double* %".730"
  %".732" = getelementptr inbounds double, double* %"R", i64 80
  store double %"W_RAnkSag_22", double* %".732"
  %".734" = getelementptr inbounds double, double* %"P", i64 27
  store double %"q_FB_T1", double* %".734"
  %".736" = getelementptr inbounds double, double* %"P", i64 28
  store double %"d_l_thigh_y", double* %".736"
  %".738" = getelementptr inbounds double, double* %"P", i64 29
  store double %"q_FB_T3", double* %".738"
  %".740" = getelementptr inbounds double, double* %"V", i64 27
  store double %"V_0_10", double* %".740"
  %".742" = getelementptr inbounds double, double* %"V", i64 28
  store double              0x0, double* %".742"
  %".744" = getelementptr inbounds double, double* %"V", i64 29
  store double %"V_2_10", double* %".744"
  %".746" = getelementptr inbounds double, double* %"OM", i64 27
  store double              0x0, double* %".746"
  %".748" = getelementptr inbounds double, double* %"OM", i64 28
  store double %"OM_LHipSag_y", double* %".748"
  %".750" = getelementptr inbounds double, double* %"OM", i64 29
  store double              0x0, double* %".750"
  %".752" = getelementptr inbounds double, double* %"R", i64 81
  store double %"W_LHipSag_00", double* %".752"
  %".754" = getelementptr inbounds double, double* %"R", i64 82
  store double              0x0, double* %".754"
  %".756" = getelementptr inbounds double, double* %"R", i64 83
  store double %"W_LHipSag_02", double* %".756"
  %".758" = getelementptr inbounds double, double* %"R", i64 84
  store double              0x0, double* %".758"
  %".760" = getelementptr inbounds double, double* %"R", i64 85
  store double 0x3ff0000000000000, double* %".760"
  %".762" = getelementptr inbounds double, double* %"R", i64 86
  store double              0x0, double* %".762"
  %".764" = getelementptr inbounds double, double* %"R", i64 87
  store double %"W_LHipSag_20", double* %".764"
  %".766" = getelementptr inbounds double, double* %"R", i64 88
  store double              0x0, double* %".766"
  %".768" = getelementptr inbounds double, double* %"R", i64 89
  store double %"W_LHipSag_22", double* %".768"
  %".770" = getelementptr inbounds double, double* %"P", i64 30
  store double %"P_LKneeSag_x", double* %".770"
  %".772" = getelementptr inbounds double, double* %"P", i64 31
  store double %"d_l_thigh_y", double* %".772"
  %".774" = getelementptr inbounds double, double* %"P", i64 32
  store double %"P_LKneeSag_z", double* %".774"
  %".776" = getelementptr inbounds double, double* %"V", i64 30
  store double %"V_0_11", double* %".776"
  %".778" = getelementptr inbounds double, double* %"V", i64 31
  store double              0x0, double* %".778"
  %".780" = getelementptr inbounds double, double* %"V", i64 32
  store double %"V_2_11", double* %".780"
  %".782" = getelementptr inbounds double, double* %"OM", i64 30
  store double              0x0, double* %".782"
  %".784" = getelementptr inbounds double, double* %"OM", i64 31
  store double %"OM_LKneeSag_y", double* %".784"
  %".786" = getelementptr inbounds double, double* %"OM", i64 32
  store double              0x0, double* %".786"
  %".788" = getelementptr inbounds double, double* %"R", i64 90
  store double %"W_LKneeSag_00", double* %".788"
  %".790" = getelementptr inbounds double, double* %"R", i64 91
  store double              0x0, double* %".790"
  %".792" = getelementptr inbounds double, double* %"R", i64 92
  store double %"W_LKneeSag_02", double* %".792"
  %".794" = getelementptr inbounds double, double* %"R", i64 93
  store double              0x0, double* %".794"
  %".796" = getelementptr inbounds double, double* %"R", i64 94
  store double 0x3ff0000000000000, double* %".796"
  %".798" = getelementptr inbounds double, double* %"R", i64 95
  store double              0x0, double* %".798"
  %".800" = getelementptr inbounds double, double* %"R", i64 96
  store double %"W_LKneeSag_20", double* %".800"
  %".802" = getelementptr inbounds double, double* %"R", i64 97
  store double              0x0, double* %".802"
  %".804" = getelementptr inbounds double, double* %"R", i64 98
  store double %"W_LKneeSag_22", double* %".804"
  %".806" = getelementptr inbounds double, double* %"P", i64 33
  store double %"P_LAnkSag_x", double* %".806"
  %".808" = getelementptr inbounds double, double* %"P", i64 34
  store double %"d_l_thigh_y", double* %".808"
  %".810" = getelementptr inbounds double, double* %"P", i64 35
  store double %"P_LAnkSag_z", double* %".810"
  %".812" = getelementptr inbounds double, double* %"V", i64 33
  store double %"V_0_12", double* %".812"
  %".814" = getelementptr inbounds double, double* %"V", i64 34
  store double              0x0, double* %".814"
  %".816" = getelementptr inbounds double, double* %"V", i64 35
  store double %"V_2_12", double* %".816"
  %".818" = getelementptr inbounds double, double* %"OM", i64 33
  store double              0x0, double* %".818"
  %".820" = getelementptr inbounds double, double* %"OM", i64 34
  store double %"OM_LAnkSag_y", double* %".820"
  %".822" = getelementptr inbounds double, double* %"OM", i64 35
  store double              0x0, double* %".822"
  %".824" = getelementptr inbounds double, double* %"R", i64 99
  store double %"W_LAnkSag_00", double* %".824"
  %".826" = getelementptr inbounds double, double* %"R", i64 100
  store double              0x0, double* %".826"
  %".828" = getelementptr inbounds double, double* %"R", i64 101
  store double %"W_LAnkSag_02", double* %".828"
  %".830" = getelementptr inbounds double, double* %"R", i64 102
  store double              0x0, double* %".830"
  %".832" = getelementptr inbounds double, double* %"R", i64 103
  store double 0x3ff0000000000000, double* %".832"
  %".834" = getelementptr inbounds double, double* %"R", i64 104
  store double              0x0, double* %".834"
  %".836" = getelementptr inbounds double, double* %"R", i64 105
  store double %"W_LAnkSag_20", double* %".836"
  %".838" = getelementptr inbounds double, double* %"R", i64 106
  store double              0x0, double* %".838"
  %".840" = getelementptr inbounds double, double* %"R", i64 107
  store double %"W_LAnkSag_22", double* %".840"
  %".842" = getelementptr inbounds double, double* %"P", i64 36
  store double %"PT_l_heel_x", double* %".842"
  %".844" = getelementptr inbounds double, double* %"P", i64 37
  store double %"d_l_thigh_y", double* %".844"
  %".846" = getelementptr inbounds double, double* %"P", i64 38
  store double %"PT_l_heel_z", double* %".846"
  %".848" = getelementptr inbounds double, double* %"V", i64 36
  store double %"V_0_13", double* %".848"
  %".850" = getelementptr inbounds double, double* %"V", i64 37
  store double              0x0, double* %".850"
  %".852" = getelementptr inbounds double, double* %"V", i64 38
  store double %"V_2_13", double* %".852"
  %".854" = getelementptr inbounds double, double* %"OM", i64 36
  store double              0x0, double* %".854"
  %".856" = getelementptr inbounds double, double* %"OM", i64 37
  store double %"OM_LAnkSag_y", double* %".856"
  %".858" = getelementptr inbounds double, double* %"OM", i64 38
  store double              0x0, double* %".858"
  %".860" = getelementptr inbounds double, double* %"R", i64 108
  store double %"W_LAnkSag_00", double* %".860"
  %".862" = getelementptr inbounds double, double* %"R", i64 109
  store double              0x0, double* %".862"
  %".864" = getelementptr inbounds double, double* %"R", i64 110
  store double %"W_LAnkSag_02", double* %".864"
  %".866" = getelementptr inbounds double, double* %"R", i64 111
  store double              0x0, double* %".866"
  %".868" = getelementptr inbounds double, double* %"R", i64 112
  store double 0x3ff0000000000000, double* %".868"
  %".870" = getelementptr inbounds double, double* %"R", i64 113
  store double              0x0, double* %".870"
  %".872" = getelementptr inbounds double, double* %"R", i64 114
  store double %"W_LAnkSag_20", double* %".872"
  %".874" = getelementptr inbounds double, double* %"R", i64 115
  store double              0x0, double* %".874"
  %".876" = getelementptr inbounds double, double* %"R", i64 116
  store double %"W_LAnkSag_22", double* %".876"
  %".878" = getelementptr inbounds double, double* %"P", i64 39
  store double %"PT_l_ball_x", double* %".878"
  %".880" = getelementptr inbounds double, double* %"P", i64 40
  store double %"d_l_thigh_y", double* %".880"
  %".882" = getelementptr inbounds double, double* %"P", i64 41
  store double %"PT_l_ball_z", double* %".882"
  %".884" = getelementptr inbounds double, double* %"V", i64 39
  store double %"V_0_14", double* %".884"
  %".886" = getelementptr inbounds double, double* %"V", i64 40
  store double              0x0, double* %".886"
  %".888" = getelementptr inbounds double, double* %"V", i64 41
  store double %"V_2_14", double* %".888"
  %".890" = getelementptr inbounds double, double* %"OM", i64 39
  store double              0x0, double* %".890"
  %".892" = getelementptr inbounds double, double* %"OM", i64 40
  store double %"OM_LAnkSag_y", double* %".892"
  %".894" = getelementptr inbounds double, double* %"OM", i64 41
  store double              0x0, double* %".894"
  %".896" = getelementptr inbounds double, double* %"R", i64 117
  store double %"W_LAnkSag_00", double* %".896"
  %".898" = getelementptr inbounds double, double* %"R", i64 118
  store double              0x0, double* %".898"
  %".900" = getelementptr inbounds double, double* %"R", i64 119
  store double %"W_LAnkSag_02", double* %".900"
  %".902" = getelementptr inbounds double, double* %"R", i64 120
  store double              0x0, double* %".902"
  %".904" = getelementptr inbounds double, double* %"R", i64 121
  store double 0x3ff0000000000000, double* %".904"
  %".906" = getelementptr inbounds double, double* %"R", i64 122
  store double              0x0, double* %".906"
  %".908" = getelementptr inbounds double, double* %"R", i64 123
  store double %"W_LAnkSag_20", double* %".908"
  %".910" = getelementptr inbounds double, double* %"R", i64 124
  store double              0x0, double* %".910"
  %".912" = getelementptr inbounds double, double* %"R", i64 125
  store double %"W_LAnkSag_22", double* %".912"
  %".914" = getelementptr inbounds double, double* %"P", i64 42
  store double %"PT_l_sole_x", double* %".914"
  %".916" = getelementptr inbounds double, double* %"P", i64 43
  store double %"d_l_thigh_y", double* %".916"
  %".918" = getelementptr inbounds double, double* %"P", i64 44
  store double %"PT_l_sole_z", double* %".918"
  %".920" = getelementptr inbounds double, double* %"V", i64 42
  store double %"V_0_15", double* %".920"
  %".922" = getelementptr inbounds double, double* %"V", i64 43
  store double              0x0, double* %".922"
  %".924" = getelementptr inbounds double, double* %"V", i64 44
  store double %"V_2_15", double* %".924"
  %".926" = getelementptr inbounds double, double* %"OM", i64 42
  store double              0x0, double* %".926"
  %".928" = getelementptr inbounds double, double* %"OM", i64 43
  store double %"OM_LAnkSag_y", double* %".928"
  %".930" = getelementptr inbounds double, double* %"OM", i64 44
  store double              0x0, double* %".930"
  %".932" = getelementptr inbounds double, double* %"R", i64 126
  store double %"W_LAnkSag_00", double* %".932"
  %".934" = getelementptr inbounds double, double* %"R", i64 127
  store double              0x0, double* %".934"
  %".936" = getelementptr inbounds double, double* %"R", i64 128
  store double %"W_LAnkSag_02", double* %".936"
  %".938" = getelementptr inbounds double, double* %"R", i64 129
  store double              0x0, double* %".938"
  %".940" = getelementptr inbounds double, double* %"R", i64 130
  store double 0x3ff0000000000000, double* %".940"
  %".942" = getelementptr inbounds double, double* %"R", i64 131
  store double              0x0, double* %".942"
  %".944" = getelementptr inbounds double, double* %"R", i64 132
  store double %"W_LAnkSag_20", double* %".944"
  %".946" = getelementptr inbounds double, double* %"R", i64 133
  store double              0x0, double* %".946"
  %".948" = getelementptr inbounds double, double* %"R", i64 134
  store double %"W_LAnkSag_22", double* %".948"
  ret void
}

declare double @"llvm.cos.f64"(double %".1")

declare double @"llvm.sin.f64"(double %".1")
