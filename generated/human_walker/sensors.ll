; ModuleID = "mbs_human_walker_sensors_c9b72b3bc95fdfa8"
target triple = "unknown-unknown-unknown"
target datalayout = ""

define void @"mbs_human_walker_sensors_c9b72b3bc95fdfa8"(double* noalias %"q", double* noalias %"qd", double* noalias %"params", double* noalias %"P", double* noalias %"R", double* noalias %"V", double* noalias %"OM", double* noalias %"J", double* noalias %"JdQd") noinline nounwind
{
entry:
  %".11" = bitcast double* %"J" to i8*
  call void @"llvm.memset.p0i8.i64"(i8* %".11", i8 0, i64 6480, i1 0)
  %".13" = getelementptr inbounds double, double* %"q", i64 2
  %".14" = load double, double* %".13"
  %"C_FB_R2" = call double @"llvm.cos.f64"(double %".14")
  %".16" = getelementptr inbounds double, double* %"qd", i64 0
  %"qd_FB_T1" = load double, double* %".16"
  %".18" = fmul double %"C_FB_R2", %"qd_FB_T1"
  %".19" = getelementptr inbounds double, double* %"q", i64 2
  %".20" = load double, double* %".19"
  %"S_FB_R2" = call double @"llvm.sin.f64"(double %".20")
  %".22" = getelementptr inbounds double, double* %"qd", i64 1
  %"qd_FB_T3" = load double, double* %".22"
  %".24" = fmul double %"S_FB_R2", %"qd_FB_T3"
  %"V_FB_R2_x" = fsub double %".18", %".24"
  %".26" = fmul double %"C_FB_R2", %"qd_FB_T3"
  %".27" = fmul double %"S_FB_R2", %"qd_FB_T1"
  %"V_FB_R2_z" = fadd double %".26", %".27"
  %".29" = fmul double %"C_FB_R2", %"V_FB_R2_x"
  %".30" = fmul double %"S_FB_R2", %"V_FB_R2_z"
  %"V_0" = fadd double %".29", %".30"
  %".32" = fmul double %"C_FB_R2", %"V_FB_R2_z"
  %".33" = fmul double %"S_FB_R2", %"V_FB_R2_x"
  %"V_2" = fsub double %".32", %".33"
  %".35" = getelementptr inbounds double, double* %"q", i64 0
  %"q_FB_T1" = load double, double* %".35"
  %".37" = getelementptr inbounds double, double* %"params", i64 96
  %"dpt_trunk_com_z" = load double, double* %".37"
  %".39" = fmul double %"S_FB_R2", %"dpt_trunk_com_z"
  %"PT_trunk_com_x" = fadd double %"q_FB_T1", %".39"
  %".41" = getelementptr inbounds double, double* %"q", i64 1
  %"q_FB_T3" = load double, double* %".41"
  %".43" = fmul double %"C_FB_R2", %"dpt_trunk_com_z"
  %"PT_trunk_com_z" = fadd double %"q_FB_T3", %".43"
  %".45" = getelementptr inbounds double, double* %"qd", i64 2
  %"qd_FB_R2" = load double, double* %".45"
  %"WD_trunk_com_x" = fmul double %"dpt_trunk_com_z", %"qd_FB_R2"
  %".48" = fadd double %"V_FB_R2_x", %"WD_trunk_com_x"
  %".49" = fmul double %"C_FB_R2", %".48"
  %".50" = fmul double %"S_FB_R2", %"V_FB_R2_z"
  %"V_0_2" = fadd double %".49", %".50"
  %".52" = fmul double %"C_FB_R2", %"V_FB_R2_z"
  %".53" = fadd double %"V_FB_R2_x", %"WD_trunk_com_x"
  %".54" = fmul double %"S_FB_R2", %".53"
  %"V_2_2" = fsub double %".52", %".54"
  %".56" = fsub double 0x8000000000000000, %"S_FB_R2"
  %".57" = fmul double %".56", %"WD_trunk_com_x"
  %"JdQd_0" = fmul double %".57", %"qd_FB_R2"
  %".59" = fsub double 0x8000000000000000, %"C_FB_R2"
  %".60" = fmul double %".59", %"WD_trunk_com_x"
  %"JdQd_2" = fmul double %".60", %"qd_FB_R2"
  %"J_1_0_2" = fsub double %"PT_trunk_com_z", %"q_FB_T3"
  %"J_1_2_2" = fsub double %"q_FB_T1", %"PT_trunk_com_x"
  %".64" = getelementptr inbounds double, double* %"params", i64 99
  %"dpt_head_z" = load double, double* %".64"
  %".66" = fmul double %"S_FB_R2", %"dpt_head_z"
  %"PT_head_x" = fadd double %"q_FB_T1", %".66"
  %".68" = fmul double %"C_FB_R2", %"dpt_head_z"
  %"PT_head_z" = fadd double %"q_FB_T3", %".68"
  %"WD_head_x" = fmul double %"dpt_head_z", %"qd_FB_R2"
  %".71" = fadd double %"V_FB_R2_x", %"WD_head_x"
  %".72" = fmul double %"C_FB_R2", %".71"
  %".73" = fmul double %"S_FB_R2", %"V_FB_R2_z"
  %"V_0_3" = fadd double %".72", %".73"
  %".75" = fmul double %"C_FB_R2", %"V_FB_R2_z"
  %".76" = fadd double %"V_FB_R2_x", %"WD_head_x"
  %".77" = fmul double %"S_FB_R2", %".76"
  %"V_2_3" = fsub double %".75", %".77"
  %".79" = fsub double 0x8000000000000000, %"S_FB_R2"
  %".80" = fmul double %".79", %"WD_head_x"
  %"JdQd_0_2" = fmul double %".80", %"qd_FB_R2"
  %".82" = fsub double 0x8000000000000000, %"C_FB_R2"
  %".83" = fmul double %".82", %"WD_head_x"
  %"JdQd_2_2" = fmul double %".83", %"qd_FB_R2"
  %"J_2_0_2" = fsub double %"PT_head_z", %"q_FB_T3"
  %"J_2_2_2" = fsub double %"q_FB_T1", %"PT_head_x"
  %".87" = getelementptr inbounds double, double* %"q", i64 3
  %".88" = load double, double* %".87"
  %"C_RHipSag" = call double @"llvm.cos.f64"(double %".88")
  %".90" = fmul double %"C_RHipSag", %"V_FB_R2_x"
  %".91" = getelementptr inbounds double, double* %"q", i64 3
  %".92" = load double, double* %".91"
  %"S_RHipSag" = call double @"llvm.sin.f64"(double %".92")
  %".94" = fmul double %"S_RHipSag", %"V_FB_R2_z"
  %"V_RHipSag_x" = fsub double %".90", %".94"
  %".96" = fmul double %"C_RHipSag", %"V_FB_R2_z"
  %".97" = fmul double %"S_RHipSag", %"V_FB_R2_x"
  %"V_RHipSag_z" = fadd double %".96", %".97"
  %".99" = fmul double %"C_FB_R2", %"C_RHipSag"
  %".100" = fmul double %"S_FB_R2", %"S_RHipSag"
  %"W_RHipSag_00" = fsub double %".99", %".100"
  %".102" = fmul double %"C_FB_R2", %"S_RHipSag"
  %".103" = fmul double %"C_RHipSag", %"S_FB_R2"
  %"W_RHipSag_02" = fadd double %".102", %".103"
  %".105" = fmul double %"V_RHipSag_x", %"W_RHipSag_00"
  %".106" = fmul double %"V_RHipSag_z", %"W_RHipSag_02"
  %"V_0_4" = fadd double %".105", %".106"
  %".108" = fsub double 0x8000000000000000, %"C_FB_R2"
  %".109" = fmul double %".108", %"S_RHipSag"
  %".110" = fmul double %"C_RHipSag", %"S_FB_R2"
  %"W_RHipSag_20" = fsub double %".109", %".110"
  %".112" = fmul double %"C_FB_R2", %"C_RHipSag"
  %".113" = fmul double %"S_FB_R2", %"S_RHipSag"
  %"W_RHipSag_22" = fsub double %".112", %".113"
  %".115" = fmul double %"V_RHipSag_x", %"W_RHipSag_20"
  %".116" = fmul double %"V_RHipSag_z", %"W_RHipSag_22"
  %"V_2_4" = fadd double %".115", %".116"
  %".118" = getelementptr inbounds double, double* %"qd", i64 3
  %"qd_RHipSag" = load double, double* %".118"
  %"OM_RHipSag_y" = fadd double %"qd_FB_R2", %"qd_RHipSag"
  %".121" = getelementptr inbounds double, double* %"params", i64 28
  %"d_r_shank_z" = load double, double* %".121"
  %".123" = fmul double %"W_RHipSag_02", %"d_r_shank_z"
  %"P_RKneeSag_x" = fadd double %"q_FB_T1", %".123"
  %".125" = fmul double %"W_RHipSag_22", %"d_r_shank_z"
  %"P_RKneeSag_z" = fadd double %"q_FB_T3", %".125"
  %".127" = getelementptr inbounds double, double* %"q", i64 4
  %".128" = load double, double* %".127"
  %"C_RKneeSag" = call double @"llvm.cos.f64"(double %".128")
  %".130" = fmul double %"OM_RHipSag_y", %"d_r_shank_z"
  %".131" = fadd double %"V_RHipSag_x", %".130"
  %".132" = fmul double %"C_RKneeSag", %".131"
  %".133" = getelementptr inbounds double, double* %"q", i64 4
  %".134" = load double, double* %".133"
  %"S_RKneeSag" = call double @"llvm.sin.f64"(double %".134")
  %".136" = fmul double %"S_RKneeSag", %"V_RHipSag_z"
  %"V_RKneeSag_x" = fsub double %".132", %".136"
  %".138" = fmul double %"C_RKneeSag", %"V_RHipSag_z"
  %".139" = fmul double %"OM_RHipSag_y", %"d_r_shank_z"
  %".140" = fadd double %"V_RHipSag_x", %".139"
  %".141" = fmul double %"S_RKneeSag", %".140"
  %"V_RKneeSag_z" = fadd double %".138", %".141"
  %".143" = fmul double %"C_RKneeSag", %"W_RHipSag_00"
  %".144" = fmul double %"S_RKneeSag", %"W_RHipSag_02"
  %"W_RKneeSag_00" = fsub double %".143", %".144"
  %".146" = fmul double %"C_RKneeSag", %"W_RHipSag_02"
  %".147" = fmul double %"S_RKneeSag", %"W_RHipSag_00"
  %"W_RKneeSag_02" = fadd double %".146", %".147"
  %".149" = fmul double %"V_RKneeSag_x", %"W_RKneeSag_00"
  %".150" = fmul double %"V_RKneeSag_z", %"W_RKneeSag_02"
  %"V_0_5" = fadd double %".149", %".150"
  %".152" = fmul double %"C_RKneeSag", %"W_RHipSag_20"
  %".153" = fmul double %"S_RKneeSag", %"W_RHipSag_22"
  %"W_RKneeSag_20" = fsub double %".152", %".153"
  %".155" = fmul double %"C_RKneeSag", %"W_RHipSag_22"
  %".156" = fmul double %"S_RKneeSag", %"W_RHipSag_20"
  %"W_RKneeSag_22" = fadd double %".155", %".156"
  %".158" = fmul double %"V_RKneeSag_x", %"W_RKneeSag_20"
  %".159" = fmul double %"V_RKneeSag_z", %"W_RKneeSag_22"
  %"V_2_5" = fadd double %".158", %".159"
  %".161" = getelementptr inbounds double, double* %"qd", i64 4
  %"qd_RKneeSag" = load double, double* %".161"
  %"OM_RKneeSag_y" = fadd double %"OM_RHipSag_y", %"qd_RKneeSag"
  %"WR_RKneeSag_x" = fmul double %"OM_RHipSag_y", %"d_r_shank_z"
  %".165" = fmul double %"OM_RHipSag_y", %"S_RKneeSag"
  %"Ap_RKneeSag_x" = fmul double %".165", %"WR_RKneeSag_x"
  %".167" = fsub double 0x8000000000000000, %"C_RKneeSag"
  %".168" = fmul double %".167", %"OM_RHipSag_y"
  %"Ap_RKneeSag_z" = fmul double %".168", %"WR_RKneeSag_x"
  %".170" = fmul double %"Ap_RKneeSag_x", %"W_RKneeSag_00"
  %".171" = fmul double %"Ap_RKneeSag_z", %"W_RKneeSag_02"
  %"JdQd_0_3" = fadd double %".170", %".171"
  %".173" = fmul double %"Ap_RKneeSag_x", %"W_RKneeSag_20"
  %".174" = fmul double %"Ap_RKneeSag_z", %"W_RKneeSag_22"
  %"JdQd_2_3" = fadd double %".173", %".174"
  %"J_4_0_2" = fsub double %"P_RKneeSag_z", %"q_FB_T3"
  %"J_4_2_2" = fsub double %"q_FB_T1", %"P_RKneeSag_x"
  %"J_4_0_3" = fsub double %"P_RKneeSag_z", %"q_FB_T3"
  %"J_4_2_3" = fsub double %"q_FB_T1", %"P_RKneeSag_x"
  %".180" = getelementptr inbounds double, double* %"params", i64 41
  %"d_r_foot_z" = load double, double* %".180"
  %".182" = fmul double %"W_RKneeSag_02", %"d_r_foot_z"
  %"P_RAnkSag_x" = fadd double %"P_RKneeSag_x", %".182"
  %".184" = fmul double %"W_RKneeSag_22", %"d_r_foot_z"
  %"P_RAnkSag_z" = fadd double %"P_RKneeSag_z", %".184"
  %".186" = getelementptr inbounds double, double* %"q", i64 5
  %".187" = load double, double* %".186"
  %"C_RAnkSag" = call double @"llvm.cos.f64"(double %".187")
  %".189" = fmul double %"OM_RKneeSag_y", %"d_r_foot_z"
  %".190" = fadd double %"V_RKneeSag_x", %".189"
  %".191" = fmul double %"C_RAnkSag", %".190"
  %".192" = getelementptr inbounds double, double* %"q", i64 5
  %".193" = load double, double* %".192"
  %"S_RAnkSag" = call double @"llvm.sin.f64"(double %".193")
  %".195" = fmul double %"S_RAnkSag", %"V_RKneeSag_z"
  %"V_RAnkSag_x" = fsub double %".191", %".195"
  %".197" = fmul double %"C_RAnkSag", %"V_RKneeSag_z"
  %".198" = fmul double %"OM_RKneeSag_y", %"d_r_foot_z"
  %".199" = fadd double %"V_RKneeSag_x", %".198"
  %".200" = fmul double %"S_RAnkSag", %".199"
  %"V_RAnkSag_z" = fadd double %".197", %".200"
  %".202" = fmul double %"C_RAnkSag", %"W_RKneeSag_00"
  %".203" = fmul double %"S_RAnkSag", %"W_RKneeSag_02"
  %"W_RAnkSag_00" = fsub double %".202", %".203"
  %".205" = fmul double %"C_RAnkSag", %"W_RKneeSag_02"
  %".206" = fmul double %"S_RAnkSag", %"W_RKneeSag_00"
  %"W_RAnkSag_02" = fadd double %".205", %".206"
  %".208" = fmul double %"V_RAnkSag_x", %"W_RAnkSag_00"
  %".209" = fmul double %"V_RAnkSag_z", %"W_RAnkSag_02"
  %"V_0_6" = fadd double %".208", %".209"
  %".211" = fmul double %"C_RAnkSag", %"W_RKneeSag_20"
  %".212" = fmul double %"S_RAnkSag", %"W_RKneeSag_22"
  %"W_RAnkSag_20" = fsub double %".211", %".212"
  %".214" = fmul double %"C_RAnkSag", %"W_RKneeSag_22"
  %".215" = fmul double %"S_RAnkSag", %"W_RKneeSag_20"
  %"W_RAnkSag_22" = fadd double %".214", %".215"
  %".217" = fmul double %"V_RAnkSag_x", %"W_RAnkSag_20"
  %".218" = fmul double %"V_RAnkSag_z", %"W_RAnkSag_22"
  %"V_2_6" = fadd double %".217", %".218"
  %".220" = getelementptr inbounds double, double* %"qd", i64 5
  %"qd_RAnkSag" = load double, double* %".220"
  %"OM_RAnkSag_y" = fadd double %"OM_RKneeSag_y", %"qd_RAnkSag"
  %"WR_RAnkSag_x" = fmul double %"OM_RKneeSag_y", %"d_r_foot_z"
  %".224" = fmul double %"Ap_RKneeSag_x", %"C_RAnkSag"
  %".225" = fmul double %"OM_RKneeSag_y", %"WR_RAnkSag_x"
  %".226" = fsub double %"Ap_RKneeSag_z", %".225"
  %".227" = fmul double %"S_RAnkSag", %".226"
  %"Ap_RAnkSag_x" = fsub double %".224", %".227"
  %".229" = fmul double %"Ap_RKneeSag_x", %"S_RAnkSag"
  %".230" = fmul double %"OM_RKneeSag_y", %"WR_RAnkSag_x"
  %".231" = fsub double %"Ap_RKneeSag_z", %".230"
  %".232" = fmul double %"C_RAnkSag", %".231"
  %"Ap_RAnkSag_z" = fadd double %".229", %".232"
  %".234" = fmul double %"Ap_RAnkSag_x", %"W_RAnkSag_00"
  %".235" = fmul double %"Ap_RAnkSag_z", %"W_RAnkSag_02"
  %"JdQd_0_4" = fadd double %".234", %".235"
  %".237" = fmul double %"Ap_RAnkSag_x", %"W_RAnkSag_20"
  %".238" = fmul double %"Ap_RAnkSag_z", %"W_RAnkSag_22"
  %"JdQd_2_4" = fadd double %".237", %".238"
  %"J_5_0_2" = fsub double %"P_RAnkSag_z", %"q_FB_T3"
  %"J_5_2_2" = fsub double %"q_FB_T1", %"P_RAnkSag_x"
  %"J_5_0_3" = fsub double %"P_RAnkSag_z", %"q_FB_T3"
  %"J_5_2_3" = fsub double %"q_FB_T1", %"P_RAnkSag_x"
  %"J_5_0_4" = fsub double %"P_RAnkSag_z", %"P_RKneeSag_z"
  %"J_5_2_4" = fsub double %"P_RKneeSag_x", %"P_RAnkSag_x"
  %".246" = getelementptr inbounds double, double* %"params", i64 109
  %"dpt_r_heel_x" = load double, double* %".246"
  %".248" = fmul double %"W_RAnkSag_00", %"dpt_r_heel_x"
  %"PT_r_heel_x" = fadd double %"P_RAnkSag_x", %".248"
  %".250" = fmul double %"W_RAnkSag_20", %"dpt_r_heel_x"
  %"PT_r_heel_z" = fadd double %"P_RAnkSag_z", %".250"
  %".252" = fsub double 0x8000000000000000, %"OM_RAnkSag_y"
  %"WD_r_heel_z" = fmul double %".252", %"dpt_r_heel_x"
  %".254" = fmul double %"V_RAnkSag_x", %"W_RAnkSag_00"
  %".255" = fadd double %"V_RAnkSag_z", %"WD_r_heel_z"
  %".256" = fmul double %"W_RAnkSag_02", %".255"
  %"V_0_7" = fadd double %".254", %".256"
  %".258" = fmul double %"V_RAnkSag_x", %"W_RAnkSag_20"
  %".259" = fadd double %"V_RAnkSag_z", %"WD_r_heel_z"
  %".260" = fmul double %"W_RAnkSag_22", %".259"
  %"V_2_7" = fadd double %".258", %".260"
  %".262" = fmul double %"Ap_RAnkSag_z", %"W_RAnkSag_02"
  %".263" = fmul double %"OM_RAnkSag_y", %"WD_r_heel_z"
  %".264" = fadd double %"Ap_RAnkSag_x", %".263"
  %".265" = fmul double %"W_RAnkSag_00", %".264"
  %"JdQd_0_5" = fadd double %".262", %".265"
  %".267" = fmul double %"Ap_RAnkSag_z", %"W_RAnkSag_22"
  %".268" = fmul double %"OM_RAnkSag_y", %"WD_r_heel_z"
  %".269" = fadd double %"Ap_RAnkSag_x", %".268"
  %".270" = fmul double %"W_RAnkSag_20", %".269"
  %"JdQd_2_5" = fadd double %".267", %".270"
  %"J_6_0_2" = fsub double %"PT_r_heel_z", %"q_FB_T3"
  %"J_6_2_2" = fsub double %"q_FB_T1", %"PT_r_heel_x"
  %"J_6_0_3" = fsub double %"PT_r_heel_z", %"q_FB_T3"
  %"J_6_2_3" = fsub double %"q_FB_T1", %"PT_r_heel_x"
  %"J_6_0_4" = fsub double %"PT_r_heel_z", %"P_RKneeSag_z"
  %"J_6_2_4" = fsub double %"P_RKneeSag_x", %"PT_r_heel_x"
  %"J_6_0_5" = fsub double %"PT_r_heel_z", %"P_RAnkSag_z"
  %"J_6_2_5" = fsub double %"P_RAnkSag_x", %"PT_r_heel_x"
  %".280" = getelementptr inbounds double, double* %"params", i64 112
  %"dpt_r_ball_x" = load double, double* %".280"
  %".282" = fmul double %"W_RAnkSag_00", %"dpt_r_ball_x"
  %"PT_r_ball_x" = fadd double %"P_RAnkSag_x", %".282"
  %".284" = fmul double %"W_RAnkSag_20", %"dpt_r_ball_x"
  %"PT_r_ball_z" = fadd double %"P_RAnkSag_z", %".284"
  %".286" = fsub double 0x8000000000000000, %"OM_RAnkSag_y"
  %"WD_r_ball_z" = fmul double %".286", %"dpt_r_ball_x"
  %".288" = fmul double %"V_RAnkSag_x", %"W_RAnkSag_00"
  %".289" = fadd double %"V_RAnkSag_z", %"WD_r_ball_z"
  %".290" = fmul double %"W_RAnkSag_02", %".289"
  %"V_0_8" = fadd double %".288", %".290"
  %".292" = fmul double %"V_RAnkSag_x", %"W_RAnkSag_20"
  %".293" = fadd double %"V_RAnkSag_z", %"WD_r_ball_z"
  %".294" = fmul double %"W_RAnkSag_22", %".293"
  %"V_2_8" = fadd double %".292", %".294"
  %".296" = fmul double %"Ap_RAnkSag_z", %"W_RAnkSag_02"
  %".297" = fmul double %"OM_RAnkSag_y", %"WD_r_ball_z"
  %".298" = fadd double %"Ap_RAnkSag_x", %".297"
  %".299" = fmul double %"W_RAnkSag_00", %".298"
  %"JdQd_0_6" = fadd double %".296", %".299"
  %".301" = fmul double %"Ap_RAnkSag_z", %"W_RAnkSag_22"
  %".302" = fmul double %"OM_RAnkSag_y", %"WD_r_ball_z"
  %".303" = fadd double %"Ap_RAnkSag_x", %".302"
  %".304" = fmul double %"W_RAnkSag_20", %".303"
  %"JdQd_2_6" = fadd double %".301", %".304"
  %"J_7_0_2" = fsub double %"PT_r_ball_z", %"q_FB_T3"
  %"J_7_2_2" = fsub double %"q_FB_T1", %"PT_r_ball_x"
  %"J_7_0_3" = fsub double %"PT_r_ball_z", %"q_FB_T3"
  %"J_7_2_3" = fsub double %"q_FB_T1", %"PT_r_ball_x"
  %"J_7_0_4" = fsub double %"PT_r_ball_z", %"P_RKneeSag_z"
  %"J_7_2_4" = fsub double %"P_RKneeSag_x", %"PT_r_ball_x"
  %"J_7_0_5" = fsub double %"PT_r_ball_z", %"P_RAnkSag_z"
  %"J_7_2_5" = fsub double %"P_RAnkSag_x", %"PT_r_ball_x"
  %".314" = getelementptr inbounds double, double* %"params", i64 115
  %"dpt_r_sole_x" = load double, double* %".314"
  %".316" = fmul double %"W_RAnkSag_00", %"dpt_r_sole_x"
  %"PT_r_sole_x" = fadd double %"P_RAnkSag_x", %".316"
  %".318" = fmul double %"W_RAnkSag_20", %"dpt_r_sole_x"
  %"PT_r_sole_z" = fadd double %"P_RAnkSag_z", %".318"
  %".320" = fsub double 0x8000000000000000, %"OM_RAnkSag_y"
  %"WD_r_sole_z" = fmul double %".320", %"dpt_r_sole_x"
  %".322" = fmul double %"V_RAnkSag_x", %"W_RAnkSag_00"
  %".323" = fadd double %"V_RAnkSag_z", %"WD_r_sole_z"
  %".324" = fmul double %"W_RAnkSag_02", %".323"
  %"V_0_9" = fadd double %".322", %".324"
  %".326" = fmul double %"V_RAnkSag_x", %"W_RAnkSag_20"
  %".327" = fadd double %"V_RAnkSag_z", %"WD_r_sole_z"
  %".328" = fmul double %"W_RAnkSag_22", %".327"
  %"V_2_9" = fadd double %".326", %".328"
  %".330" = fmul double %"Ap_RAnkSag_z", %"W_RAnkSag_02"
  %".331" = fmul double %"OM_RAnkSag_y", %"WD_r_sole_z"
  %".332" = fadd double %"Ap_RAnkSag_x", %".331"
  %".333" = fmul double %"W_RAnkSag_00", %".332"
  %"JdQd_0_7" = fadd double %".330", %".333"
  %".335" = fmul double %"Ap_RAnkSag_z", %"W_RAnkSag_22"
  %".336" = fmul double %"OM_RAnkSag_y", %"WD_r_sole_z"
  %".337" = fadd double %"Ap_RAnkSag_x", %".336"
  %".338" = fmul double %"W_RAnkSag_20", %".337"
  %"JdQd_2_7" = fadd double %".335", %".338"
  %"J_8_0_2" = fsub double %"PT_r_sole_z", %"q_FB_T3"
  %"J_8_2_2" = fsub double %"q_FB_T1", %"PT_r_sole_x"
  %"J_8_0_3" = fsub double %"PT_r_sole_z", %"q_FB_T3"
  %"J_8_2_3" = fsub double %"q_FB_T1", %"PT_r_sole_x"
  %"J_8_0_4" = fsub double %"PT_r_sole_z", %"P_RKneeSag_z"
  %"J_8_2_4" = fsub double %"P_RKneeSag_x", %"PT_r_sole_x"
  %"J_8_0_5" = fsub double %"PT_r_sole_z", %"P_RAnkSag_z"
  %"J_8_2_5" = fsub double %"P_RAnkSag_x", %"PT_r_sole_x"
  %".348" = getelementptr inbounds double, double* %"q", i64 6
  %".349" = load double, double* %".348"
  %"C_LHipSag" = call double @"llvm.cos.f64"(double %".349")
  %".351" = fmul double %"C_LHipSag", %"V_FB_R2_x"
  %".352" = getelementptr inbounds double, double* %"q", i64 6
  %".353" = load double, double* %".352"
  %"S_LHipSag" = call double @"llvm.sin.f64"(double %".353")
  %".355" = fmul double %"S_LHipSag", %"V_FB_R2_z"
  %"V_LHipSag_x" = fsub double %".351", %".355"
  %".357" = fmul double %"C_LHipSag", %"V_FB_R2_z"
  %".358" = fmul double %"S_LHipSag", %"V_FB_R2_x"
  %"V_LHipSag_z" = fadd double %".357", %".358"
  %".360" = fmul double %"C_FB_R2", %"C_LHipSag"
  %".361" = fmul double %"S_FB_R2", %"S_LHipSag"
  %"W_LHipSag_00" = fsub double %".360", %".361"
  %".363" = fmul double %"C_FB_R2", %"S_LHipSag"
  %".364" = fmul double %"C_LHipSag", %"S_FB_R2"
  %"W_LHipSag_02" = fadd double %".363", %".364"
  %".366" = fmul double %"V_LHipSag_x", %"W_LHipSag_00"
  %".367" = fmul double %"V_LHipSag_z", %"W_LHipSag_02"
  %"V_0_10" = fadd double %".366", %".367"
  %".369" = fsub double 0x8000000000000000, %"C_FB_R2"
  %".370" = fmul double %".369", %"S_LHipSag"
  %".371" = fmul double %"C_LHipSag", %"S_FB_R2"
  %"W_LHipSag_20" = fsub double %".370", %".371"
  %".373" = fmul double %"C_FB_R2", %"C_LHipSag"
  %".374" = fmul double %"S_FB_R2", %"S_LHipSag"
  %"W_LHipSag_22" = fsub double %".373", %".374"
  %".376" = fmul double %"V_LHipSag_x", %"W_LHipSag_20"
  %".377" = fmul double %"V_LHipSag_z", %"W_LHipSag_22"
  %"V_2_10" = fadd double %".376", %".377"
  %".379" = getelementptr inbounds double, double* %"qd", i64 6
  %"qd_LHipSag" = load double, double* %".379"
  %"OM_LHipSag_y" = fadd double %"qd_FB_R2", %"qd_LHipSag"
  %".382" = getelementptr inbounds double, double* %"params", i64 67
  %"d_l_shank_z" = load double, double* %".382"
  %".384" = fmul double %"W_LHipSag_02", %"d_l_shank_z"
  %"P_LKneeSag_x" = fadd double %"q_FB_T1", %".384"
  %".386" = fmul double %"W_LHipSag_22", %"d_l_shank_z"
  %"P_LKneeSag_z" = fadd double %"q_FB_T3", %".386"
  %".388" = getelementptr inbounds double, double* %"q", i64 7
  %".389" = load double, double* %".388"
  %"C_LKneeSag" = call double @"llvm.cos.f64"(double %".389")
  %".391" = fmul double %"OM_LHipSag_y", %"d_l_shank_z"
  %".392" = fadd double %"V_LHipSag_x", %".391"
  %".393" = fmul double %"C_LKneeSag", %".392"
  %".394" = getelementptr inbounds double, double* %"q", i64 7
  %".395" = load double, double* %".394"
  %"S_LKneeSag" = call double @"llvm.sin.f64"(double %".395")
  %".397" = fmul double %"S_LKneeSag", %"V_LHipSag_z"
  %"V_LKneeSag_x" = fsub double %".393", %".397"
  %".399" = fmul double %"C_LKneeSag", %"V_LHipSag_z"
  %".400" = fmul double %"OM_LHipSag_y", %"d_l_shank_z"
  %".401" = fadd double %"V_LHipSag_x", %".400"
  %".402" = fmul double %"S_LKneeSag", %".401"
  %"V_LKneeSag_z" = fadd double %".399", %".402"
  %".404" = fmul double %"C_LKneeSag", %"W_LHipSag_00"
  %".405" = fmul double %"S_LKneeSag", %"W_LHipSag_02"
  %"W_LKneeSag_00" = fsub double %".404", %".405"
  %".407" = fmul double %"C_LKneeSag", %"W_LHipSag_02"
  %".408" = fmul double %"S_LKneeSag", %"W_LHipSag_00"
  %"W_LKneeSag_02" = fadd double %".407", %".408"
  %".410" = fmul double %"V_LKneeSag_x", %"W_LKneeSag_00"
  %".411" = fmul double %"V_LKneeSag_z", %"W_LKneeSag_02"
  %"V_0_11" = fadd double %".410", %".411"
  %".413" = fmul double %"C_LKneeSag", %"W_LHipSag_20"
  %".414" = fmul double %"S_LKneeSag", %"W_LHipSag_22"
  %"W_LKneeSag_20" = fsub double %".413", %".414"
  %".416" = fmul double %"C_LKneeSag", %"W_LHipSag_22"
  %".417" = fmul double %"S_LKneeSag", %"W_LHipSag_20"
  %"W_LKneeSag_22" = fadd double %".416", %".417"
  %".419" = fmul double %"V_LKneeSag_x", %"W_LKneeSag_20"
  %".420" = fmul double %"V_LKneeSag_z", %"W_LKneeSag_22"
  %"V_2_11" = fadd double %".419", %".420"
  %".422" = getelementptr inbounds double, double* %"qd", i64 7
  %"qd_LKneeSag" = load double, double* %".422"
  %"OM_LKneeSag_y" = fadd double %"OM_LHipSag_y", %"qd_LKneeSag"
  %"WR_LKneeSag_x" = fmul double %"OM_LHipSag_y", %"d_l_shank_z"
  %".426" = fmul double %"OM_LHipSag_y", %"S_LKneeSag"
  %"Ap_LKneeSag_x" = fmul double %".426", %"WR_LKneeSag_x"
  %".428" = fsub double 0x8000000000000000, %"C_LKneeSag"
  %".429" = fmul double %".428", %"OM_LHipSag_y"
  %"Ap_LKneeSag_z" = fmul double %".429", %"WR_LKneeSag_x"
  %".431" = fmul double %"Ap_LKneeSag_x", %"W_LKneeSag_00"
  %".432" = fmul double %"Ap_LKneeSag_z", %"W_LKneeSag_02"
  %"JdQd_0_8" = fadd double %".431", %".432"
  %".434" = fmul double %"Ap_LKneeSag_x", %"W_LKneeSag_20"
  %".435" = fmul double %"Ap_LKneeSag_z", %"W_LKneeSag_22"
  %"JdQd_2_8" = fadd double %".434", %".435"
  %"J_10_0_2" = fsub double %"P_LKneeSag_z", %"q_FB_T3"
  %"J_10_2_2" = fsub double %"q_FB_T1", %"P_LKneeSag_x"
  %"J_10_0_6" = fsub double %"P_LKneeSag_z", %"q_FB_T3"
  %"J_10_2_6" = fsub double %"q_FB_T1", %"P_LKneeSag_x"
  %".441" = getelementptr inbounds double, double* %"params", i64 80
  %"d_l_foot_z" = load double, double* %".441"
  %".443" = fmul double %"W_LKneeSag_02", %"d_l_foot_z"
  %"P_LAnkSag_x" = fadd double %"P_LKneeSag_x", %".443"
  %".445" = fmul double %"W_LKneeSag_22", %"d_l_foot_z"
  %"P_LAnkSag_z" = fadd double %"P_LKneeSag_z", %".445"
  %".447" = getelementptr inbounds double, double* %"q", i64 8
  %".448" = load double, double* %".447"
  %"C_LAnkSag" = call double @"llvm.cos.f64"(double %".448")
  %".450" = fmul double %"OM_LKneeSag_y", %"d_l_foot_z"
  %".451" = fadd double %"V_LKneeSag_x", %".450"
  %".452" = fmul double %"C_LAnkSag", %".451"
  %".453" = getelementptr inbounds double, double* %"q", i64 8
  %".454" = load double, double* %".453"
  %"S_LAnkSag" = call double @"llvm.sin.f64"(double %".454")
  %".456" = fmul double %"S_LAnkSag", %"V_LKneeSag_z"
  %"V_LAnkSag_x" = fsub double %".452", %".456"
  %".458" = fmul double %"C_LAnkSag", %"V_LKneeSag_z"
  %".459" = fmul double %"OM_LKneeSag_y", %"d_l_foot_z"
  %".460" = fadd double %"V_LKneeSag_x", %".459"
  %".461" = fmul double %"S_LAnkSag", %".460"
  %"V_LAnkSag_z" = fadd double %".458", %".461"
  %".463" = fmul double %"C_LAnkSag", %"W_LKneeSag_00"
  %".464" = fmul double %"S_LAnkSag", %"W_LKneeSag_02"
  %"W_LAnkSag_00" = fsub double %".463", %".464"
  %".466" = fmul double %"C_LAnkSag", %"W_LKneeSag_02"
  %".467" = fmul double %"S_LAnkSag", %"W_LKneeSag_00"
  %"W_LAnkSag_02" = fadd double %".466", %".467"
  %".469" = fmul double %"V_LAnkSag_x", %"W_LAnkSag_00"
  %".470" = fmul double %"V_LAnkSag_z", %"W_LAnkSag_02"
  %"V_0_12" = fadd double %".469", %".470"
  %".472" = fmul double %"C_LAnkSag", %"W_LKneeSag_20"
  %".473" = fmul double %"S_LAnkSag", %"W_LKneeSag_22"
  %"W_LAnkSag_20" = fsub double %".472", %".473"
  %".475" = fmul double %"C_LAnkSag", %"W_LKneeSag_22"
  %".476" = fmul double %"S_LAnkSag", %"W_LKneeSag_20"
  %"W_LAnkSag_22" = fadd double %".475", %".476"
  %".478" = fmul double %"V_LAnkSag_x", %"W_LAnkSag_20"
  %".479" = fmul double %"V_LAnkSag_z", %"W_LAnkSag_22"
  %"V_2_12" = fadd double %".478", %".479"
  %".481" = getelementptr inbounds double, double* %"qd", i64 8
  %"qd_LAnkSag" = load double, double* %".481"
  %"OM_LAnkSag_y" = fadd double %"OM_LKneeSag_y", %"qd_LAnkSag"
  %"WR_LAnkSag_x" = fmul double %"OM_LKneeSag_y", %"d_l_foot_z"
  %".485" = fmul double %"Ap_LKneeSag_x", %"C_LAnkSag"
  %".486" = fmul double %"OM_LKneeSag_y", %"WR_LAnkSag_x"
  %".487" = fsub double %"Ap_LKneeSag_z", %".486"
  %".488" = fmul double %"S_LAnkSag", %".487"
  %"Ap_LAnkSag_x" = fsub double %".485", %".488"
  %".490" = fmul double %"Ap_LKneeSag_x", %"S_LAnkSag"
  %".491" = fmul double %"OM_LKneeSag_y", %"WR_LAnkSag_x"
  %".492" = fsub double %"Ap_LKneeSag_z", %".491"
  %".493" = fmul double %"C_LAnkSag", %".492"
  %"Ap_LAnkSag_z" = fadd double %".490", %".493"
  %".495" = fmul double %"Ap_LAnkSag_x", %"W_LAnkSag_00"
  %".496" = fmul double %"Ap_LAnkSag_z", %"W_LAnkSag_02"
  %"JdQd_0_9" = fadd double %".495", %".496"
  %".498" = fmul double %"Ap_LAnkSag_x", %"W_LAnkSag_20"
  %".499" = fmul double %"Ap_LAnkSag_z", %"W_LAnkSag_22"
  %"JdQd_2_9" = fadd double %".498", %".499"
  %"J_11_0_2" = fsub double %"P_LAnkSag_z", %"q_FB_T3"
  %"J_11_2_2" = fsub double %"q_FB_T1", %"P_LAnkSag_x"
  %"J_11_0_6" = fsub double %"P_LAnkSag_z", %"q_FB_T3"
  %"J_11_2_6" = fsub double %"q_FB_T1", %"P_LAnkSag_x"
  %"J_11_0_7" = fsub double %"P_LAnkSag_z", %"P_LKneeSag_z"
  %"J_11_2_7" = fsub double %"P_LKneeSag_x", %"P_LAnkSag_x"
  %".507" = getelementptr inbounds double, double* %"params", i64 127
  %"dpt_l_heel_x" = load double, double* %".507"
  %".509" = fmul double %"W_LAnkSag_00", %"dpt_l_heel_x"
  %"PT_l_heel_x" = fadd double %"P_LAnkSag_x", %".509"
  %".511" = fmul double %"W_LAnkSag_20", %"dpt_l_heel_x"
  %"PT_l_heel_z" = fadd double %"P_LAnkSag_z", %".511"
  %".513" = fsub double 0x8000000000000000, %"OM_LAnkSag_y"
  %"WD_l_heel_z" = fmul double %".513", %"dpt_l_heel_x"
  %".515" = fmul double %"V_LAnkSag_x", %"W_LAnkSag_00"
  %".516" = fadd double %"V_LAnkSag_z", %"WD_l_heel_z"
  %".517" = fmul double %"W_LAnkSag_02", %".516"
  %"V_0_13" = fadd double %".515", %".517"
  %".519" = fmul double %"V_LAnkSag_x", %"W_LAnkSag_20"
  %".520" = fadd double %"V_LAnkSag_z", %"WD_l_heel_z"
  %".521" = fmul double %"W_LAnkSag_22", %".520"
  %"V_2_13" = fadd double %".519", %".521"
  %".523" = fmul double %"Ap_LAnkSag_z", %"W_LAnkSag_02"
  %".524" = fmul double %"OM_LAnkSag_y", %"WD_l_heel_z"
  %".525" = fadd double %"Ap_LAnkSag_x", %".524"
  %".526" = fmul double %"W_LAnkSag_00", %".525"
  %"JdQd_0_10" = fadd double %".523", %".526"
  %".528" = fmul double %"Ap_LAnkSag_z", %"W_LAnkSag_22"
  %".529" = fmul double %"OM_LAnkSag_y", %"WD_l_heel_z"
  %".530" = fadd double %"Ap_LAnkSag_x", %".529"
  %".531" = fmul double %"W_LAnkSag_20", %".530"
  %"JdQd_2_10" = fadd double %".528", %".531"
  %"J_12_0_2" = fsub double %"PT_l_heel_z", %"q_FB_T3"
  %"J_12_2_2" = fsub double %"q_FB_T1", %"PT_l_heel_x"
  %"J_12_0_6" = fsub double %"PT_l_heel_z", %"q_FB_T3"
  %"J_12_2_6" = fsub double %"q_FB_T1", %"PT_l_heel_x"
  %"J_12_0_7" = fsub double %"PT_l_heel_z", %"P_LKneeSag_z"
  %"J_12_2_7" = fsub double %"P_LKneeSag_x", %"PT_l_heel_x"
  %"J_12_0_8" = fsub double %"PT_l_heel_z", %"P_LAnkSag_z"
  %"J_12_2_8" = fsub double %"P_LAnkSag_x", %"PT_l_heel_x"
  %".541" = getelementptr inbounds double, double* %"params", i64 130
  %"dpt_l_ball_x" = load double, double* %".541"
  %".543" = fmul double %"W_LAnkSag_00", %"dpt_l_ball_x"
  %"PT_l_ball_x" = fadd double %"P_LAnkSag_x", %".543"
  %".545" = fmul double %"W_LAnkSag_20", %"dpt_l_ball_x"
  %"PT_l_ball_z" = fadd double %"P_LAnkSag_z", %".545"
  %".547" = fsub double 0x8000000000000000, %"OM_LAnkSag_y"
  %"WD_l_ball_z" = fmul double %".547", %"dpt_l_ball_x"
  %".549" = fmul double %"V_LAnkSag_x", %"W_LAnkSag_00"
  %".550" = fadd double %"V_LAnkSag_z", %"WD_l_ball_z"
  %".551" = fmul double %"W_LAnkSag_02", %".550"
  %"V_0_14" = fadd double %".549", %".551"
  %".553" = fmul double %"V_LAnkSag_x", %"W_LAnkSag_20"
  %".554" = fadd double %"V_LAnkSag_z", %"WD_l_ball_z"
  %".555" = fmul double %"W_LAnkSag_22", %".554"
  %"V_2_14" = fadd double %".553", %".555"
  %".557" = fmul double %"Ap_LAnkSag_z", %"W_LAnkSag_02"
  %".558" = fmul double %"OM_LAnkSag_y", %"WD_l_ball_z"
  %".559" = fadd double %"Ap_LAnkSag_x", %".558"
  %".560" = fmul double %"W_LAnkSag_00", %".559"
  %"JdQd_0_11" = fadd double %".557", %".560"
  %".562" = fmul double %"Ap_LAnkSag_z", %"W_LAnkSag_22"
  %".563" = fmul double %"OM_LAnkSag_y", %"WD_l_ball_z"
  %".564" = fadd double %"Ap_LAnkSag_x", %".563"
  %".565" = fmul double %"W_LAnkSag_20", %".564"
  %"JdQd_2_11" = fadd double %".562", %".565"
  %"J_13_0_2" = fsub double %"PT_l_ball_z", %"q_FB_T3"
  %"J_13_2_2" = fsub double %"q_FB_T1", %"PT_l_ball_x"
  %"J_13_0_6" = fsub double %"PT_l_ball_z", %"q_FB_T3"
  %"J_13_2_6" = fsub double %"q_FB_T1", %"PT_l_ball_x"
  %"J_13_0_7" = fsub double %"PT_l_ball_z", %"P_LKneeSag_z"
  %"J_13_2_7" = fsub double %"P_LKneeSag_x", %"PT_l_ball_x"
  %"J_13_0_8" = fsub double %"PT_l_ball_z", %"P_LAnkSag_z"
  %"J_13_2_8" = fsub double %"P_LAnkSag_x", %"PT_l_ball_x"
  %".575" = getelementptr inbounds double, double* %"params", i64 133
  %"dpt_l_sole_x" = load double, double* %".575"
  %".577" = fmul double %"W_LAnkSag_00", %"dpt_l_sole_x"
  %"PT_l_sole_x" = fadd double %"P_LAnkSag_x", %".577"
  %".579" = fmul double %"W_LAnkSag_20", %"dpt_l_sole_x"
  %"PT_l_sole_z" = fadd double %"P_LAnkSag_z", %".579"
  %".581" = fsub double 0x8000000000000000, %"OM_LAnkSag_y"
  %"WD_l_sole_z" = fmul double %".581", %"dpt_l_sole_x"
  %".583" = fmul double %"V_LAnkSag_x", %"W_LAnkSag_00"
  %".584" = fadd double %"V_LAnkSag_z", %"WD_l_sole_z"
  %".585" = fmul double %"W_LAnkSag_02", %".584"
  %"V_0_15" = fadd double %".583", %".585"
  %".587" = fmul double %"V_LAnkSag_x", %"W_LAnkSag_20"
  %".588" = fadd double %"V_LAnkSag_z", %"WD_l_sole_z"
  %".589" = fmul double %"W_LAnkSag_22", %".588"
  %"V_2_15" = fadd double %".587", %".589"
  %".591" = fmul double %"Ap_LAnkSag_z", %"W_LAnkSag_02"
  %".592" = fmul double %"OM_LAnkSag_y", %"WD_l_sole_z"
  %".593" = fadd double %"Ap_LAnkSag_x", %".592"
  %".594" = fmul double %"W_LAnkSag_00", %".593"
  %"JdQd_0_12" = fadd double %".591", %".594"
  %".596" = fmul double %"Ap_LAnkSag_z", %"W_LAnkSag_22"
  %".597" = fmul double %"OM_LAnkSag_y", %"WD_l_sole_z"
  %".598" = fadd double %"Ap_LAnkSag_x", %".597"
  %".599" = fmul double %"W_LAnkSag_20", %".598"
  %"JdQd_2_12" = fadd double %".596", %".599"
  %"J_14_0_2" = fsub double %"PT_l_sole_z", %"q_FB_T3"
  %"J_14_2_2" = fsub double %"q_FB_T1", %"PT_l_sole_x"
  %"J_14_0_6" = fsub double %"PT_l_sole_z", %"q_FB_T3"
  %"J_14_2_6" = fsub double %"q_FB_T1", %"PT_l_sole_x"
  %"J_14_0_7" = fsub double %"PT_l_sole_z", %"P_LKneeSag_z"
  %"J_14_2_7" = fsub double %"P_LKneeSag_x", %"PT_l_sole_x"
  %"J_14_0_8" = fsub double %"PT_l_sole_z", %"P_LAnkSag_z"
  %"J_14_2_8" = fsub double %"P_LAnkSag_x", %"PT_l_sole_x"
  %".609" = fsub double 0x8000000000000000, %"S_FB_R2"
  %".610" = fsub double 0x8000000000000000, %"S_FB_R2"
  %".611" = fsub double 0x8000000000000000, %"S_FB_R2"
  %".612" = getelementptr inbounds double, double* %"params", i64 14
  %"d_r_thigh_y" = load double, double* %".612"
  %".614" = getelementptr inbounds double, double* %"params", i64 53
  %"d_l_thigh_y" = load double, double* %".614"
  %".616" = getelementptr inbounds double, double* %"P", i64 0
  store double %"q_FB_T1", double* %".616"
  %".618" = getelementptr inbounds double, double* %"P", i64 1
  store double              0x0, double* %".618"
  %".620" = getelementptr inbounds double, double* %"P", i64 2
  store double %"q_FB_T3", double* %".620"
  %".622" = getelementptr inbounds double, double* %"V", i64 0
  store double %"V_0", double* %".622"
  %".624" = getelementptr inbounds double, double* %"V", i64 1
  store double              0x0, double* %".624"
  %".626" = getelementptr inbounds double, double* %"V", i64 2
  store double %"V_2", double* %".626"
  %".628" = getelementptr inbounds double, double* %"OM", i64 0
  store double              0x0, double* %".628"
  %".630" = getelementptr inbounds double, double* %"OM", i64 1
  store double %"qd_FB_R2", double* %".630"
  %".632" = getelementptr inbounds double, double* %"OM", i64 2
  store double              0x0, double* %".632"
  %".634" = getelementptr inbounds double, double* %"R", i64 0
  store double %"C_FB_R2", double* %".634"
  %".636" = getelementptr inbounds double, double* %"R", i64 1
  store double              0x0, double* %".636"
  %".638" = getelementptr inbounds double, double* %"R", i64 2
  store double %"S_FB_R2", double* %".638"
  %".640" = getelementptr inbounds double, double* %"R", i64 3
  store double              0x0, double* %".640"
  %".642" = getelementptr inbounds double, double* %"R", i64 4
  store double 0x3ff0000000000000, double* %".642"
  %".644" = getelementptr inbounds double, double* %"R", i64 5
  store double              0x0, double* %".644"
  %".646" = getelementptr inbounds double, double* %"R", i64 6
  store double %".609", double* %".646"
  %".648" = getelementptr inbounds double, double* %"R", i64 7
  store double              0x0, double* %".648"
  %".650" = getelementptr inbounds double, double* %"R", i64 8
  store double %"C_FB_R2", double* %".650"
  %".652" = getelementptr inbounds double, double* %"JdQd", i64 0
  store double              0x0, double* %".652"
  %".654" = getelementptr inbounds double, double* %"JdQd", i64 1
  store double              0x0, double* %".654"
  %".656" = getelementptr inbounds double, double* %"JdQd", i64 2
  store double              0x0, double* %".656"
  %".658" = getelementptr inbounds double, double* %"JdQd", i64 3
  store double              0x0, double* %".658"
  %".660" = getelementptr inbounds double, double* %"JdQd", i64 4
  store double              0x0, double* %".660"
  %".662" = getelementptr inbounds double, double* %"JdQd", i64 5
  store double              0x0, double* %".662"
  %".664" = getelementptr inbounds double, double* %"J", i64 0
  store double 0x3ff0000000000000, double* %".664"
  %".666" = getelementptr inbounds double, double* %"J", i64 19
  store double 0x3ff0000000000000, double* %".666"
  %".668" = getelementptr inbounds double, double* %"J", i64 38
  store double 0x3ff0000000000000, double* %".668"
  %".670" = getelementptr inbounds double, double* %"P", i64 3
  store double %"PT_trunk_com_x", double* %".670"
  %".672" = getelementptr inbounds double, double* %"P", i64 4
  store double              0x0, double* %".672"
  %".674" = getelementptr inbounds double, double* %"P", i64 5
  store double %"PT_trunk_com_z", double* %".674"
  %".676" = getelementptr inbounds double, double* %"V", i64 3
  store double %"V_0_2", double* %".676"
  %".678" = getelementptr inbounds double, double* %"V", i64 4
  store double              0x0, double* %".678"
  %".680" = getelementptr inbounds double, double* %"V", i64 5
  store double %"V_2_2", double* %".680"
  %".682" = getelementptr inbounds double, double* %"OM", i64 3
  store double              0x0, double* %".682"
  %".684" = getelementptr inbounds double, double* %"OM", i64 4
  store double %"qd_FB_R2", double* %".684"
  %".686" = getelementptr inbounds double, double* %"OM", i64 5
  store double              0x0, double* %".686"
  %".688" = getelementptr inbounds double, double* %"R", i64 9
  store double %"C_FB_R2", double* %".688"
  %".690" = getelementptr inbounds double, double* %"R", i64 10
  store double              0x0, double* %".690"
  %".692" = getelementptr inbounds double, double* %"R", i64 11
  store double %"S_FB_R2", double* %".692"
  %".694" = getelementptr inbounds double, double* %"R", i64 12
  store double              0x0, double* %".694"
  %".696" = getelementptr inbounds double, double* %"R", i64 13
  store double 0x3ff0000000000000, double* %".696"
  %".698" = getelementptr inbounds double, double* %"R", i64 14
  store double              0x0, double* %".698"
  %".700" = getelementptr inbounds double, double* %"R", i64 15
  store double %".610", double* %".700"
  %".702" = getelementptr inbounds double, double* %"R", i64 16
  store double              0x0, double* %".702"
  %".704" = getelementptr inbounds double, double* %"R", i64 17
  store double %"C_FB_R2", double* %".704"
  %".706" = getelementptr inbounds double, double* %"JdQd", i64 6
  store double %"JdQd_0", double* %".706"
  %".708" = getelementptr inbounds double, double* %"JdQd", i64 7
  store double              0x0, double* %".708"
  %".710" = getelementptr inbounds double, double* %"JdQd", i64 8
  store double %"JdQd_2", double* %".710"
  %".712" = getelementptr inbounds double, double* %"JdQd", i64 9
  store double              0x0, double* %".712"
  %".714" = getelementptr inbounds double, double* %"JdQd", i64 10
  store double              0x0, double* %".714"
  %".716" = getelementptr inbounds double, double* %"JdQd", i64 11
  store double              0x0, double* %".716"
  %".718" = getelementptr inbounds double, double* %"J", i64 54
  store double 0x3ff0000000000000, double* %".718"
  %".720" = getelementptr inbounds double, double* %"J", i64 73
  store double 0x3ff0000000000000, double* %".720"
  %".722" = getelementptr inbounds double, double* %"J", i64 56
  store double %"J_1_0_2", double* %".722"
  %".724" = getelementptr inbounds double, double* %"J", i64 74
  store double %"J_1_2_2", double* %".724"
  %".726" = getelementptr inbounds double, double* %"J", i64 92
  store double 0x3ff0000000000000, double* %".726"
  %".728" = getelementptr inbounds double, double* %"P", i64 6
  store double %"PT_head_x", double* %".728"
  %".730" = getelementptr inbounds double, double* %"P", i64 7
  store double              0x0, double* %".730"
  %".732" = getelementptr inbounds double, double* %"P", i64 8
  store double %"PT_head_z", double* %".732"
  %".734" = getelementptr inbounds double, double* %"V", i64 6
  store double %"V_0_3", double* %".734"
  %".736" = getelementptr inbounds double, double* %"V", i64 7
  store double              0x0, double* %".736"
  %".738" = getelementptr inbounds double, double* %"V", i64 8
  store double %"V_2_3", double* %".738"
  %".740" = getelementptr inbounds double, double* %"OM", i64 6
  store double              0x0, double* %".740"
  %".742" = getelementptr inbounds double, double* %"OM", i64 7
  store double %"qd_FB_R2", double* %".742"
  %".744" = getelementptr inbounds double, double* %"OM", i64 8
  store double              0x0, double* %".744"
  %".746" = getelementptr inbounds double, double* %"R", i64 18
  store double %"C_FB_R2", double* %".746"
  %".748" = getelementptr inbounds double, double* %"R", i64 19
  store double              0x0, double* %".748"
  %".750" = getelementptr inbounds double, double* %"R", i64 20
  store double %"S_FB_R2", double* %".750"
  %".752" = getelementptr inbounds double, double* %"R", i64 21
  store double              0x0, double* %".752"
  %".754" = getelementptr inbounds double, double* %"R", i64 22
  store double 0x3ff0000000000000, double* %".754"
  %".756" = getelementptr inbounds double, double* %"R", i64 23
  store double              0x0, double* %".756"
  %".758" = getelementptr inbounds double, double* %"R", i64 24
  store double %".611", double* %".758"
  %".760" = getelementptr inbounds double, double* %"R", i64 25
  store double              0x0, double* %".760"
  %".762" = getelementptr inbounds double, double* %"R", i64 26
  store double %"C_FB_R2", double* %".762"
  %".764" = getelementptr inbounds double, double* %"JdQd", i64 12
  store double %"JdQd_0_2", double* %".764"
  %".766" = getelementptr inbounds double, double* %"JdQd", i64 13
  store double              0x0, double* %".766"
  %".768" = getelementptr inbounds double, double* %"JdQd", i64 14
  store double %"JdQd_2_2", double* %".768"
  %".770" = getelementptr inbounds double, double* %"JdQd", i64 15
  store double              0x0, double* %".770"
  %".772" = getelementptr inbounds double, double* %"JdQd", i64 16
  store double              0x0, double* %".772"
  %".774" = getelementptr inbounds double, double* %"JdQd", i64 17
  store double              0x0, double* %".774"
  %".776" = getelementptr inbounds double, double* %"J", i64 108
  store double 0x3ff0000000000000, double* %".776"
  %".778" = getelementptr inbounds double, double* %"J", i64 127
  store double 0x3ff0000000000000, double* %".778"
  %".780" = getelementptr inbounds double, double* %"J", i64 110
  store double %"J_2_0_2", double* %".780"
  %".782" = getelementptr inbounds double, double* %"J", i64 128
  store double %"J_2_2_2", double* %".782"
  %".784" = getelementptr inbounds double, double* %"J", i64 146
  store double 0x3ff0000000000000, double* %".784"
  %".786" = getelementptr inbounds double, double* %"P", i64 9
  store double %"q_FB_T1", double* %".786"
  %".788" = getelementptr inbounds double, double* %"P", i64 10
  store double %"d_r_thigh_y", double* %".788"
  %".790" = getelementptr inbounds double, double* %"P", i64 11
  store double %"q_FB_T3", double* %".790"
  %".792" = getelementptr inbounds double, double* %"V", i64 9
  store double %"V_0_4", double* %".792"
  %".794" = getelementptr inbounds double, double* %"V", i64 10
  store double              0x0, double* %".794"
  %".796" = getelementptr inbounds double, double* %"V", i64 11
  store double %"V_2_4", double* %".796"
  %".798" = getelementptr inbounds double, double* %"OM", i64 9
  store double              0x0, double* %".798"
  %".800" = getelementptr inbounds double, double* %"OM", i64 10
  store double %"OM_RHipSag_y", double* %".800"
  %".802" = getelementptr inbounds double, double* %"OM", i64 11
  store double              0x0, double* %".802"
  %".804" = getelementptr inbounds double, double* %"R", i64 27
  store double %"W_RHipSag_00", double* %".804"
  %".806" = getelementptr inbounds double, double* %"R", i64 28
  store double              0x0, double* %".806"
  %".808" = getelementptr inbounds double, double* %"R", i64 29
  store double %"W_RHipSag_02", double* %".808"
  %".810" = getelementptr inbounds double, double* %"R", i64 30
  store double              0x0, double* %".810"
  %".812" = getelementptr inbounds double, double* %"R", i64 31
  store double 0x3ff0000000000000, double* %".812"
  %".814" = getelementptr inbounds double, double* %"R", i64 32
  store double              0x0, double* %".814"
  %".816" = getelementptr inbounds double, double* %"R", i64 33
  store double %"W_RHipSag_20", double* %".816"
  %".818" = getelementptr inbounds double, double* %"R", i64 34
  store double              0x0, double* %".818"
  %".820" = getelementptr inbounds double, double* %"R", i64 35
  store double %"W_RHipSag_22", double* %".820"
  %".822" = getelementptr inbounds double, double* %"JdQd", i64 18
  store double              0x0, double* %".822"
  %".824" = getelementptr inbounds double, double* %"JdQd", i64 19
  store double              0x0, double* %".824"
  %".826" = getelementptr inbounds double, double* %"JdQd", i64 20
  store double              0x0, double* %".826"
  %".828" = getelementptr inbounds double, double* %"JdQd", i64 21
  store double              0x0, double* %".828"
  %".830" = getelementptr inbounds double, double* %"JdQd", i64 22
  store double              0x0, double* %".830"
  %".832" = getelementptr inbounds double, double* %"JdQd", i64 23
  store double              0x0, double* %".832"
  %".834" = getelementptr inbounds double, double* %"J", i64 162
  store double 0x3ff0000000000000, double* %".834"
  %".836" = getelementptr inbounds double, double* %"J", i64 181
  store double 0x3ff0000000000000, double* %".836"
  %".838" = getelementptr inbounds double, double* %"J", i64 200
  store double 0x3ff0000000000000, double* %".838"
  %".840" = getelementptr inbounds double, double* %"J", i64 201
  store double 0x3ff0000000000000, double* %".840"
  %".842" = getelementptr inbounds double, double* %"P", i64 12
  store double %"P_RKneeSag_x", double* %".842"
  %".844" = getelementptr inbounds double, double* %"P", i64 13
  store double %"d_r_thigh_y", double* %".844"
  %".846" = getelementptr inbounds double, double* %"P", i64 14
  store double %"P_RKneeSag_z", double* %".846"
  %".848" = getelementptr inbounds double, double* %"V", i64 12
  store double %"V_0_5", double* %".848"
  %".850" = getelementptr inbounds double, double* %"V", i64 13
  store double              0x0, double* %".850"
  %".852" = getelementptr inbounds double, double* %"V", i64 14
  store double %"V_2_5", double* %".852"
  %".854" = getelementptr inbounds double, double* %"OM", i64 12
  store double              0x0, double* %".854"
  %".856" = getelementptr inbounds double, double* %"OM", i64 13
  store double %"OM_RKneeSag_y", double* %".856"
  %".858" = getelementptr inbounds double, double* %"OM", i64 14
  store double              0x0, double* %".858"
  %".860" = getelementptr inbounds double, double* %"R", i64 36
  store double %"W_RKneeSag_00", double* %".860"
  %".862" = getelementptr inbounds double, double* %"R", i64 37
  store double              0x0, double* %".862"
  %".864" = getelementptr inbounds double, double* %"R", i64 38
  store double %"W_RKneeSag_02", double* %".864"
  %".866" = getelementptr inbounds double, double* %"R", i64 39
  store double              0x0, double* %".866"
  %".868" = getelementptr inbounds double, double* %"R", i64 40
  store double 0x3ff0000000000000, double* %".868"
  %".870" = getelementptr inbounds double, double* %"R", i64 41
  store double              0x0, double* %".870"
  %".872" = getelementptr inbounds double, double* %"R", i64 42
  store double %"W_RKneeSag_20", double* %".872"
  %".874" = getelementptr inbounds double, double* %"R", i64 43
  store double              0x0, double* %".874"
  %".876" = getelementptr inbounds double, double* %"R", i64 44
  store double %"W_RKneeSag_22", double* %".876"
  %".878" = getelementptr inbounds double, double* %"JdQd", i64 24
  store double %"JdQd_0_3", double* %".878"
  %".880" = getelementptr inbounds double, double* %"JdQd", i64 25
  store double              0x0, double* %".880"
  %".882" = getelementptr inbounds double, double* %"JdQd", i64 26
  store double %"JdQd_2_3", double* %".882"
  %".884" = getelementptr inbounds double, double* %"JdQd", i64 27
  store double              0x0, double* %".884"
  %".886" = getelementptr inbounds double, double* %"JdQd", i64 28
  store double              0x0, double* %".886"
  %".888" = getelementptr inbounds double, double* %"JdQd", i64 29
  store double              0x0, double* %".888"
  %".890" = getelementptr inbounds double, double* %"J", i64 216
  store double 0x3ff0000000000000, double* %".890"
  %".892" = getelementptr inbounds double, double* %"J", i64 235
  store double 0x3ff0000000000000, double* %".892"
  %".894" = getelementptr inbounds double, double* %"J", i64 218
  store double %"J_4_0_2", double* %".894"
  %".896" = getelementptr inbounds double, double* %"J", i64 236
  store double %"J_4_2_2", double* %".896"
  %".898" = getelementptr inbounds double, double* %"J", i64 254
  store double 0x3ff0000000000000, double* %".898"
  %".900" = getelementptr inbounds double, double* %"J", i64 219
  store double %"J_4_0_3", double* %".900"
  %".902" = getelementptr inbounds double, double* %"J", i64 237
  store double %"J_4_2_3", double* %".902"
  %".904" = getelementptr inbounds double, double* %"J", i64 255
  store double 0x3ff0000000000000, double* %".904"
  %".906" = getelementptr inbounds double, double* %"J", i64 256
  store double 0x3ff0000000000000, double* %".906"
  %".908" = getelementptr inbounds double, double* %"P", i64 15
  store double %"P_RAnkSag_x", double* %".908"
  %".910" = getelementptr inbounds double, double* %"P", i64 16
  store double %"d_r_thigh_y", double* %".910"
  %".912" = getelementptr inbounds double, double* %"P", i64 17
  store double %"P_RAnkSag_z", double* %".912"
  %".914" = getelementptr inbounds double, double* %"V", i64 15
  store double %"V_0_6", double* %".914"
  %".916" = getelementptr inbounds double, double* %"V", i64 16
  store double              0x0, double* %".916"
  %".918" = getelementptr inbounds double, double* %"V", i64 17
  store double %"V_2_6", double* %".918"
  %".920" = getelementptr inbounds double, double* %"OM", i64 15
  store double              0x0, double* %".920"
  %".922" = getelementptr inbounds double, double* %"OM", i64 16
  store double %"OM_RAnkSag_y", double* %".922"
  %".924" = getelementptr inbounds double, double* %"OM", i64 17
  store double              0x0, double* %".924"
  %".926" = getelementptr inbounds double, double* %"R", i64 45
  store double %"W_RAnkSag_00", double* %".926"
  %".928" = getelementptr inbounds double, double* %"R", i64 46
  store double              0x0, double* %".928"
  %".930" = getelementptr inbounds double, double* %"R", i64 47
  store double %"W_RAnkSag_02", double* %".930"
  %".932" = getelementptr inbounds double, double* %"R", i64 48
  store double              0x0, double* %".932"
  %".934" = getelementptr inbounds double, double* %"R", i64 49
  store double 0x3ff0000000000000, double* %".934"
  %".936" = getelementptr inbounds double, double* %"R", i64 50
  store double              0x0, double* %".936"
  %".938" = getelementptr inbounds double, double* %"R", i64 51
  store double %"W_RAnkSag_20", double* %".938"
  %".940" = getelementptr inbounds double, double* %"R", i64 52
  store double              0x0, double* %".940"
  %".942" = getelementptr inbounds double, double* %"R", i64 53
  store double %"W_RAnkSag_22", double* %".942"
  %".944" = getelementptr inbounds double, double* %"JdQd", i64 30
  store double %"JdQd_0_4", double* %".944"
  %".946" = getelementptr inbounds double, double* %"JdQd", i64 31
  store double              0x0, double* %".946"
  %".948" = getelementptr inbounds double, double* %"JdQd", i64 32
  store double %"JdQd_2_4", double* %".948"
  %".950" = getelementptr inbounds double, double* %"JdQd", i64 33
  store double              0x0, double* %".950"
  %".952" = getelementptr inbounds double, double* %"JdQd", i64 34
  store double              0x0, double* %".952"
  %".954" = getelementptr inbounds double, double* %"JdQd", i64 35
  store double              0x0, double* %".954"
  %".956" = getelementptr inbounds double, double* %"J", i64 270
  store double 0x3ff0000000000000, double* %".956"
  %".958" = getelementptr inbounds double, double* %"J", i64 289
  store double 0x3ff0000000000000, double* %".958"
  %".960" = getelementptr inbounds double, double* %"J", i64 272
  store double %"J_5_0_2", double* %".960"
  %".962" = getelementptr inbounds double, double* %"J", i64 290
  store double %"J_5_2_2", double* %".962"
  %".964" = getelementptr inbounds double, double* %"J", i64 308
  store double 0x3ff0000000000000, double* %".964"
  %".966" = getelementptr inbounds double, double* %"J", i64 273
  store double %"J_5_0_3", double* %".966"
  %".968" = getelementptr inbounds double, double* %"J", i64 291
  store double %"J_5_2_3", double* %".968"
  %".970" = getelementptr inbounds double, double* %"J", i64 309
  store double 0x3ff0000000000000, double* %".970"
  %".972" = getelementptr inbounds double, double* %"J", i64 274
  store double %"J_5_0_4", double* %".972"
  %".974" = getelementptr inbounds double, double* %"J", i64 292
  store double %"J_5_2_4", double* %".974"
  %".976" = getelementptr inbounds double, double* %"J", i64 310
  store double 0x3ff0000000000000, double* %".976"
  %".978" = getelementptr inbounds double, double* %"J", i64 311
  store double 0x3ff0000000000000, double* %".978"
  %".980" = getelementptr inbounds double, double* %"P", i64 18
  store double %"PT_r_heel_x", double* %".980"
  %".982" = getelementptr inbounds double, double* %"P", i64 19
  store double %"d_r_thigh_y", double* %".982"
  %".984" = getelementptr inbounds double, double* %"P", i64 20
  store double %"PT_r_heel_z", double* %".984"
  %".986" = getelementptr inbounds double, double* %"V", i64 18
  store double %"V_0_7", double* %".986"
  %".988" = getelementptr inbounds double, double* %"V", i64 19
  store double              0x0, double* %".988"
  %".990" = getelementptr inbounds double, double* %"V", i64 20
  store double %"V_2_7", double* %".990"
  %".992" = getelementptr inbounds double, double* %"OM", i64 18
  store double              0x0, double* %".992"
  %".994" = getelementptr inbounds double, double* %"OM", i64 19
  store double %"OM_RAnkSag_y", double* %".994"
  %".996" = getelementptr inbounds double, double* %"OM", i64 20
  store double              0x0, double* %".996"
  %".998" = getelementptr inbounds double, double* %"R", i64 54
  store double %"W_RAnkSag_00", double* %".998"
  %".1000" = getelementptr inbounds double, double* %"R", i64 55
  store double              0x0, double* %".1000"
  %".1002" = getelementptr inbounds double, double* %"R", i64 56
  store double %"W_RAnkSag_02", double* %".1002"
  %".1004" = getelementptr inbounds double, double* %"R", i64 57
  store double              0x0, double* %".1004"
  %".1006" = getelementptr inbounds double, double* %"R", i64 58
  store double 0x3ff0000000000000, double* %".1006"
  %".1008" = getelementptr inbounds double, double* %"R", i64 59
  store double              0x0, double* %".1008"
  %".1010" = getelementptr inbounds double, double* %"R", i64 60
  store double %"W_RAnkSag_20", double* %".1010"
  %".1012" = getelementptr inbounds double, double* %"R", i64 61
  store double              0x0, double* %".1012"
  %".1014" = getelementptr inbounds double, double* %"R", i64 62
  store double %"W_RAnkSag_22", double* %".1014"
  %".1016" = getelementptr inbounds double, double* %"JdQd", i64 36
  store double %"JdQd_0_5", double* %".1016"
  %".1018" = getelementptr inbounds double, double* %"JdQd", i64 37
  store double              0x0, double* %".1018"
  %".1020" = getelementptr inbounds double, double* %"JdQd", i64 38
  store double %"JdQd_2_5", double* %".1020"
  %".1022" = getelementptr inbounds double, double* %"JdQd", i64 39
  store double              0x0, double* %".1022"
  %".1024" = getelementptr inbounds double, double* %"JdQd", i64 40
  store double              0x0, double* %".1024"
  %".1026" = getelementptr inbounds double, double* %"JdQd", i64 41
  store double              0x0, double* %".1026"
  %".1028" = getelementptr inbounds double, double* %"J", i64 324
  store double 0x3ff0000000000000, double* %".1028"
  %".1030" = getelementptr inbounds double, double* %"J", i64 343
  store double 0x3ff0000000000000, double* %".1030"
  %".1032" = getelementptr inbounds double, double* %"J", i64 326
  store double %"J_6_0_2", double* %".1032"
  %".1034" = getelementptr inbounds double, double* %"J", i64 344
  store double %"J_6_2_2", double* %".1034"
  %".1036" = getelementptr inbounds double, double* %"J", i64 362
  store double 0x3ff0000000000000, double* %".1036"
  %".1038" = getelementptr inbounds double, double* %"J", i64 327
  store double %"J_6_0_3", double* %".1038"
  %".1040" = getelementptr inbounds double, double* %"J", i64 345
  store double %"J_6_2_3", double* %".1040"
  %".1042" = getelementptr inbounds double, double* %"J", i64 363
  store double 0x3ff0000000000000, double* %".1042"
  %".1044" = getelementptr inbounds double, double* %"J", i64 328
  store double %"J_6_0_4", double* %".1044"
  %".1046" = getelementptr inbounds double, double* %"J", i64 346
  store double %"J_6_2_4", double* %".1046"
  %".1048" = getelementptr inbounds double, double* %"J", i64 364
  store double 0x3ff0000000000000, double* %".1048"
  %".1050" = getelementptr inbounds double, double* %"J", i64 329
  store double %"J_6_0_5", double* %".1050"
  %".1052" = getelementptr inbounds double, double* %"J", i64 347
  store double %"J_6_2_5", double* %".1052"
  %".1054" = getelementptr inbounds double, double* %"J", i64 365
  store double 0x3ff0000000000000, double* %".1054"
  %".1056" = getelementptr inbounds double, double* %"P", i64 21
  store double %"PT_r_ball_x", double* %".1056"
  %".1058" = getelementptr inbounds double, double* %"P", i64 22
  store double %"d_r_thigh_y", double* %".1058"
  %".1060" = getelementptr inbounds double, double* %"P", i64 23
  store double %"PT_r_ball_z", double* %".1060"
  %".1062" = getelementptr inbounds double, double* %"V", i64 21
  store double %"V_0_8", double* %".1062"
  %".1064" = getelementptr inbounds double, double* %"V", i64 22
  store double              0x0, double* %".1064"
  %".1066" = getelementptr inbounds double, double* %"V", i64 23
  store double %"V_2_8", double* %".1066"
  %".1068" = getelementptr inbounds double, double* %"OM", i64 21
  store double              0x0, double* %".1068"
  %".1070" = getelementptr inbounds double, double* %"OM", i64 22
  store double %"OM_RAnkSag_y", double* %".1070"
  %".1072" = getelementptr inbounds double, double* %"OM", i64 23
  store double              0x0, double* %".1072"
  %".1074" = getelementptr inbounds double, double* %"R", i64 63
  store double %"W_RAnkSag_00", double* %".1074"
  %".1076" = getelementptr inbounds double, double* %"R", i64 64
  store double              0x0, double* %".1076"
  %".1078" = getelementptr inbounds double, double* %"R", i64 65
  store double %"W_RAnkSag_02", double* %".1078"
  %".1080" = getelementptr inbounds double, double* %"R", i64 66
  store double              0x0, double* %".1080"
  %".1082" = getelementptr inbounds double, double* %"R", i64 67
  store double 0x3ff0000000000000, double* %".1082"
  %".1084" = getelementptr inbounds double, double* %"R", i64 68
  store double              0x0, double* %".1084"
  %".1086" = getelementptr inbounds double, double* %"R", i64 69
  store double %"W_RAnkSag_20", double* %".1086"
  %".1088" = getelementptr inbounds double, double* %"R", i64 70
  store double              0x0, double* %".1088"
  %".1090" = getelementptr inbounds double, double* %"R", i64 71
  store double %"W_RAnkSag_22", double* %".1090"
  %".1092" = getelementptr inbounds double, double* %"JdQd", i64 42
  store double %"JdQd_0_6", double* %".1092"
  %".1094" = getelementptr inbounds double, double* %"JdQd", i64 43
  store double              0x0, double* %".1094"
  %".1096" = getelementptr inbounds double, double* %"JdQd", i64 44
  store double %"JdQd_2_6", double* %".1096"
  %".1098" = getelementptr inbounds double, double* %"JdQd", i64 45
  store double              0x0, double* %".1098"
  %".1100" = getelementptr inbounds double, double* %"JdQd", i64 46
  store double              0x0, double* %".1100"
  %".1102" = getelementptr inbounds double, double* %"JdQd", i64 47
  store double              0x0, double* %".1102"
  %".1104" = getelementptr inbounds double, double* %"J", i64 378
  store double 0x3ff0000000000000, double* %".1104"
  %".1106" = getelementptr inbounds double, double* %"J", i64 397
  store double 0x3ff0000000000000, double* %".1106"
  %".1108" = getelementptr inbounds double, double* %"J", i64 380
  store double %"J_7_0_2", double* %".1108"
  %".1110" = getelementptr inbounds double, double* %"J", i64 398
  store double %"J_7_2_2", double* %".1110"
  %".1112" = getelementptr inbounds double, double* %"J", i64 416
  store double 0x3ff0000000000000, double* %".1112"
  %".1114" = getelementptr inbounds double, double* %"J", i64 381
  store double %"J_7_0_3", double* %".1114"
  %".1116" = getelementptr inbounds double, double* %"J", i64 399
  store double %"J_7_2_3", double* %".1116"
  %".1118" = getelementptr inbounds double, double* %"J", i64 417
  store double 0x3ff0000000000000, double* %".1118"
  %".1120" = getelementptr inbounds double, double* %"J", i64 382
  store double %"J_7_0_4", double* %".1120"
  %".1122" = getelementptr inbounds double, double* %"J", i64 400
  store double %"J_7_2_4", double* %".1122"
  %".1124" = getelementptr inbounds double, double* %"J", i64 418
  store double 0x3ff0000000000000, double* %".1124"
  %".1126" = getelementptr inbounds double, double* %"J", i64 383
  store double %"J_7_0_5", double* %".1126"
  %".1128" = getelementptr inbounds double, double* %"J", i64 401
  store double %"J_7_2_5", double* %".1128"
  %".1130" = getelementptr inbounds double, double* %"J", i64 419
  store double 0x3ff0000000000000, double* %".1130"
  %".1132" = getelementptr inbounds double, double* %"P", i64 24
  store double %"PT_r_sole_x", double* %".1132"
  %".1134" = getelementptr inbounds double, double* %"P", i64 25
  store double %"d_r_thigh_y", double* %".1134"
  %".1136" = getelementptr inbounds double, double* %"P", i64 26
  store double %"PT_r_sole_z", double* %".1136"
  %".1138" = getelementptr inbounds double, double* %"V", i64 24
  store double %"V_0_9", double* %".1138"
  %".1140" = getelementptr inbounds double, double* %"V", i64 25
  store double              0x0, double* %".1140"
  %".1142" = getelementptr inbounds double, double* %"V", i64 26
  store double %"V_2_9", double* %".1142"
  %".1144" = getelementptr inbounds double, double* %"OM", i64 24
  store double              0x0, double* %".1144"
  %".1146" = getelementptr inbounds double, double* %"OM", i64 25
  store double %"OM_RAnkSag_y", double* %".1146"
  %".1148" = getelementptr inbounds double, double* %"OM", i64 26
  store double              0x0, double* %".1148"
  %".1150" = getelementptr inbounds double, double* %"R", i64 72
  store double %"W_RAnkSag_00", double* %".1150"
  %".1152" = getelementptr inbounds double, double* %"R", i64 73
  store double              0x0, double* %".1152"
  %".1154" = getelementptr inbounds double, double* %"R", i64 74
  store double %"W_RAnkSag_02", double* %".1154"
  %".1156" = getelementptr inbounds double, double* %"R", i64 75
  store double              0x0, double* %".1156"
  %".1158" = getelementptr inbounds double, double* %"R", i64 76
  store double 0x3ff0000000000000, double* %".1158"
  %".1160" = getelementptr inbounds double, double* %"R", i64 77
  store double              0x0, double* %".1160"
  %".1162" = getelementptr inbounds double, double* %"R", i64 78
  store double %"W_RAnkSag_20", double* %".1162"
  %".1164" = getelementptr inbounds double, double* %"R", i64 79
  store double              0x0, double* %".1164"
  %".1166" = getelementptr inbounds double, double* %"R", i64 80
  store double %"W_RAnkSag_22", double* %".1166"
  %".1168" = getelementptr inbounds double, double* %"JdQd", i64 48
  store double %"JdQd_0_7", double* %".1168"
  %".1170" = getelementptr inbounds double, double* %"JdQd", i64 49
  store double              0x0, double* %".1170"
  %".1172" = getelementptr inbounds double, double* %"JdQd", i64 50
  store double %"JdQd_2_7", double* %".1172"
  %".1174" = getelementptr inbounds double, double* %"JdQd", i64 51
  store double              0x0, double* %".1174"
  %".1176" = getelementptr inbounds double, double* %"JdQd", i64 52
  store double              0x0, double* %".1176"
  %".1178" = getelementptr inbounds double, double* %"JdQd", i64 53
  store double              0x0, double* %".1178"
  %".1180" = getelementptr inbounds double, double* %"J", i64 432
  store double 0x3ff0000000000000, double* %".1180"
  %".1182" = getelementptr inbounds double, double* %"J", i64 451
  store double 0x3ff0000000000000, double* %".1182"
  %".1184" = getelementptr inbounds double, double* %"J", i64 434
  store double %"J_8_0_2", double* %".1184"
  %".1186" = getelementptr inbounds double, double* %"J", i64 452
  store double %"J_8_2_2", double* %".1186"
  %".1188" = getelementptr inbounds double, double* %"J", i64 470
  store double 0x3ff0000000000000, double* %".1188"
  %".1190" = getelementptr inbounds double, double* %"J", i64 435
  store double %"J_8_0_3", double* %".1190"
  %".1192" = getelementptr inbounds double, double* %"J", i64 453
  store double %"J_8_2_3", double* %".1192"
  %".1194" = getelementptr inbounds double, double* %"J", i64 471
  store double 0x3ff0000000000000, double* %".1194"
  %".1196" = getelementptr inbounds double, double* %"J", i64 436
  store double %"J_8_0_4", double* %".1196"
  %".1198" = getelementptr inbounds double, double* %"J", i64 454
  store double %"J_8_2_4", double* %".1198"
  %".1200" = getelementptr inbounds double, double* %"J", i64 472
  store double 0x3ff0000000000000, double* %".1200"
  %".1202" = getelementptr inbounds double, double* %"J", i64 437
  store double %"J_8_0_5", double* %".1202"
  %".1204" = getelementptr inbounds double, double* %"J", i64 455
  store double %"J_8_2_5", double* %".1204"
  %".1206" = getelementptr inbounds double, double* %"J", i64 473
  store double 0x3ff0000000000000, double* %".1206"
  %".1208" = getelementptr inbounds double, double* %"P", i64 27
  store double %"q_FB_T1", double* %".1208"
  %".1210" = getelementptr inbounds double, double* %"P", i64 28
  store double %"d_l_thigh_y", double* %".1210"
  %".1212" = getelementptr inbounds double, double* %"P", i64 29
  store double %"q_FB_T3", double* %".1212"
  %".1214" = getelementptr inbounds double, double* %"V", i64 27
  store double %"V_0_10", double* %".1214"
  %".1216" = getelementptr inbounds double, double* %"V", i64 28
  store double              0x0, double* %".1216"
  %".1218" = getelementptr inbounds double, double* %"V", i64 29
  store double %"V_2_10", double* %".1218"
  %".1220" = getelementptr inbounds double, double* %"OM", i64 27
  store double              0x0, double* %".1220"
  %".1222" = getelementptr inbounds double, double* %"OM", i64 28
  store double %"OM_LHipSag_y", double* %".1222"
  %".1224" = getelementptr inbounds double, double* %"OM", i64 29
  store double              0x0, double* %".1224"
  %".1226" = getelementptr inbounds double, double* %"R", i64 81
  store double %"W_LHipSag_00", double* %".1226"
  %".1228" = getelementptr inbounds double, double* %"R", i64 82
  store double              0x0, double* %".1228"
  %".1230" = getelementptr inbounds double, double* %"R", i64 83
  store double %"W_LHipSag_02", double* %".1230"
  %".1232" = getelementptr inbounds double, double* %"R", i64 84
  store double              0x0, double* %".1232"
  %".1234" = getelementptr inbounds double, double* %"R", i64 85
  store double 0x3ff0000000000000, double* %".1234"
  %".1236" = getelementptr inbounds double, double* %"R", i64 86
  store double              0x0, double* %".1236"
  %".1238" = getelementptr inbounds double, double* %"R", i64 87
  store double %"W_LHipSag_20", double* %".1238"
  %".1240" = getelementptr inbounds double, double* %"R", i64 88
  store double              0x0, double* %".1240"
  %".1242" = getelementptr inbounds double, double* %"R", i64 89
  store double %"W_LHipSag_22", double* %".1242"
  %".1244" = getelementptr inbounds double, double* %"JdQd", i64 54
  store double              0x0, double* %".1244"
  %".1246" = getelementptr inbounds double, double* %"JdQd", i64 55
  store double              0x0, double* %".1246"
  %".1248" = getelementptr inbounds double, double* %"JdQd", i64 56
  store double              0x0, double* %".1248"
  %".1250" = getelementptr inbounds double, double* %"JdQd", i64 57
  store double              0x0, double* %".1250"
  %".1252" = getelementptr inbounds double, double* %"JdQd", i64 58
  store double              0x0, double* %".1252"
  %".1254" = getelementptr inbounds double, double* %"JdQd", i64 59
  store double              0x0, double* %".1254"
  %".1256" = getelementptr inbounds double, double* %"J", i64 486
  store double 0x3ff0000000000000, double* %".1256"
  %".1258" = getelementptr inbounds double, double* %"J", i64 505
  store double 0x3ff0000000000000, double* %".1258"
  %".1260" = getelementptr inbounds double, double* %"J", i64 524
  store double 0x3ff0000000000000, double* %".1260"
  %".1262" = getelementptr inbounds double, double* %"J", i64 528
  store double 0x3ff0000000000000, double* %".1262"
  %".1264" = getelementptr inbounds double, double* %"P", i64 30
  store double %"P_LKneeSag_x", double* %".1264"
  %".1266" = getelementptr inbounds double, double* %"P", i64 31
  store double %"d_l_thigh_y", double* %".1266"
  %".1268" = getelementptr inbounds double, double* %"P", i64 32
  store double %"P_LKneeSag_z", double* %".1268"
  %".1270" = getelementptr inbounds double, double* %"V", i64 30
  store double %"V_0_11", double* %".1270"
  %".1272" = getelementptr inbounds double, double* %"V", i64 31
  store double              0x0, double* %".1272"
  %".1274" = getelementptr inbounds double, double* %"V", i64 32
  store double %"V_2_11", double* %".1274"
  %".1276" = getelementptr inbounds double, double* %"OM", i64 30
  store double              0x0, double* %".1276"
  %".1278" = getelementptr inbounds double, double* %"OM", i64 31
  store double %"OM_LKneeSag_y", double* %".1278"
  %".1280" = getelementptr inbounds double, double* %"OM", i64 32
  store double              0x0, double* %".1280"
  %".1282" = getelementptr inbounds double, double* %"R", i64 90
  store double %"W_LKneeSag_00", double* %".1282"
  %".1284" = getelementptr inbounds double, double* %"R", i64 91
  store double              0x0, double* %".1284"
  %".1286" = getelementptr inbounds double, double* %"R", i64 92
  store double %"W_LKneeSag_02", double* %".1286"
  %".1288" = getelementptr inbounds double, double* %"R", i64 93
  store double              0x0, double* %".1288"
  %".1290" = getelementptr inbounds double, double* %"R", i64 94
  store double 0x3ff0000000000000, double* %".1290"
  %".1292" = getelementptr inbounds double, double* %"R", i64 95
  store double              0x0, double* %".1292"
  %".1294" = getelementptr inbounds double, double* %"R", i64 96
  store double %"W_LKneeSag_20", double* %".1294"
  %".1296" = getelementptr inbounds double, double* %"R", i64 97
  store double              0x0, double* %".1296"
  %".1298" = getelementptr inbounds double, double* %"R", i64 98
  store double %"W_LKneeSag_22", double* %".1298"
  %".1300" = getelementptr inbounds double, double* %"JdQd", i64 60
  store double %"JdQd_0_8", double* %".1300"
  %".1302" = getelementptr inbounds double, double* %"JdQd", i64 61
  store double              0x0, double* %".1302"
  %".1304" = getelementptr inbounds double, double* %"JdQd", i64 62
  store double %"JdQd_2_8", double* %".1304"
  %".1306" = getelementptr inbounds double, double* %"JdQd", i64 63
  store double              0x0, double* %".1306"
  %".1308" = getelementptr inbounds double, double* %"JdQd", i64 64
  store double              0x0, double* %".1308"
  %".1310" = getelementptr inbounds double, double* %"JdQd", i64 65
  store double              0x0, double* %".1310"
  %".1312" = getelementptr inbounds double, double* %"J", i64 540
  store double 0x3ff0000000000000, double* %".1312"
  %".1314" = getelementptr inbounds double, double* %"J", i64 559
  store double 0x3ff0000000000000, double* %".1314"
  %".1316" = getelementptr inbounds double, double* %"J", i64 542
  store double %"J_10_0_2", double* %".1316"
  %".1318" = getelementptr inbounds double, double* %"J", i64 560
  store double %"J_10_2_2", double* %".1318"
  %".1320" = getelementptr inbounds double, double* %"J", i64 578
  store double 0x3ff0000000000000, double* %".1320"
  %".1322" = getelementptr inbounds double, double* %"J", i64 546
  store double %"J_10_0_6", double* %".1322"
  %".1324" = getelementptr inbounds double, double* %"J", i64 564
  store double %"J_10_2_6", double* %".1324"
  %".1326" = getelementptr inbounds double, double* %"J", i64 582
  store double 0x3ff0000000000000, double* %".1326"
  %".1328" = getelementptr inbounds double, double* %"J", i64 583
  store double 0x3ff0000000000000, double* %".1328"
  %".1330" = getelementptr inbounds double, double* %"P", i64 33
  store double %"P_LAnkSag_x", double* %".1330"
  %".1332" = getelementptr inbounds double, double* %"P", i64 34
  store double %"d_l_thigh_y", double* %".1332"
  %".1334" = getelementptr inbounds double, double* %"P", i64 35
  store double %"P_LAnkSag_z", double* %".1334"
  %".1336" = getelementptr inbounds double, double* %"V", i64 33
  store double %"V_0_12", double* %".1336"
  %".1338" = getelementptr inbounds double, double* %"V", i64 34
  store double              0x0, double* %".1338"
  %".1340" = getelementptr inbounds double, double* %"V", i64 35
  store double %"V_2_12", double* %".1340"
  %".1342" = getelementptr inbounds double, double* %"OM", i64 33
  store double              0x0, double* %".1342"
  %".1344" = getelementptr inbounds double, double* %"OM", i64 34
  store double %"OM_LAnkSag_y", double* %".1344"
  %".1346" = getelementptr inbounds double, double* %"OM", i64 35
  store double              0x0, double* %".1346"
  %".1348" = getelementptr inbounds double, double* %"R", i64 99
  store double %"W_LAnkSag_00", double* %".1348"
  %".1350" = getelementptr inbounds double, double* %"R", i64 100
  store double              0x0, double* %".1350"
  %".1352" = getelementptr inbounds double, double* %"R", i64 101
  store double %"W_LAnkSag_02", double* %".1352"
  %".1354" = getelementptr inbounds double, double* %"R", i64 102
  store double              0x0, double* %".1354"
  %".1356" = getelementptr inbounds double, double* %"R", i64 103
  store double 0x3ff0000000000000, double* %".1356"
  %".1358" = getelementptr inbounds double, double* %"R", i64 104
  store double              0x0, double* %".1358"
  %".1360" = getelementptr inbounds double, double* %"R", i64 105
  store double %"W_LAnkSag_20", double* %".1360"
  %".1362" = getelementptr inbounds double, double* %"R", i64 106
  store double              0x0, double* %".1362"
  %".1364" = getelementptr inbounds double, double* %"R", i64 107
  store double %"W_LAnkSag_22", double* %".1364"
  %".1366" = getelementptr inbounds double, double* %"JdQd", i64 66
  store double %"JdQd_0_9", double* %".1366"
  %".1368" = getelementptr inbounds double, double* %"JdQd", i64 67
  store double              0x0, double* %".1368"
  %".1370" = getelementptr inbounds double, double* %"JdQd", i64 68
  store double %"JdQd_2_9", double* %".1370"
  %".1372" = getelementptr inbounds double, double* %"JdQd", i64 69
  store double              0x0, double* %".1372"
  %".1374" = getelementptr inbounds double, double* %"JdQd", i64 70
  store double              0x0, double* %".1374"
  %".1376" = getelementptr inbounds double, double* %"JdQd", i64 71
  store double              0x0, double* %".1376"
  %".1378" = getelementptr inbounds double, double* %"J", i64 594
  store double 0x3ff0000000000000, double* %".1378"
  %".1380" = getelementptr inbounds double, double* %"J", i64 613
  store double 0x3ff0000000000000, double* %".1380"
  %".1382" = getelementptr inbounds double, double* %"J", i64 596
  store double %"J_11_0_2", double* %".1382"
  %".1384" = getelementptr inbounds double, double* %"J", i64 614
  store double %"J_11_2_2", double* %".1384"
  %".1386" = getelementptr inbounds double, double* %"J", i64 632
  store double 0x3ff0000000000000, double* %".1386"
  %".1388" = getelementptr inbounds double, double* %"J", i64 600
  store double %"J_11_0_6", double* %".1388"
  %".1390" = getelementptr inbounds double, double* %"J", i64 618
  store double %"J_11_2_6", double* %".1390"
  %".1392" = getelementptr inbounds double, double* %"J", i64 636
  store double 0x3ff0000000000000, double* %".1392"
  %".1394" = getelementptr inbounds double, double* %"J", i64 601
  store double %"J_11_0_7", double* %".1394"
  %".1396" = getelementptr inbounds double, double* %"J", i64 619
  store double %"J_11_2_7", double* %".1396"
  %".1398" = getelementptr inbounds double, double* %"J", i64 637
  store double 0x3ff0000000000000, double* %".1398"
  %".1400" = getelementptr inbounds double, double* %"J", i64 638
  store double 0x3ff0000000000000, double* %".1400"
  %".1402" = getelementptr inbounds double, double* %"P", i64 36
  store double %"PT_l_heel_x", double* %".1402"
  %".1404" = getelementptr inbounds double, double* %"P", i64 37
  store double %"d_l_thigh_y", double* %".1404"
  %".1406" = getelementptr inbounds double, double* %"P", i64 38
  store double %"PT_l_heel_z", double* %".1406"
  %".1408" = getelementptr inbounds double, double* %"V", i64 36
  store double %"V_0_13", double* %".1408"
  %".1410" = getelementptr inbounds double, double* %"V", i64 37
  store double              0x0, double* %".1410"
  %".1412" = getelementptr inbounds double, double* %"V", i64 38
  store double %"V_2_13", double* %".1412"
  %".1414" = getelementptr inbounds double, double* %"OM", i64 36
  store double              0x0, double* %".1414"
  %".1416" = getelementptr inbounds double, double* %"OM", i64 37
  store double %"OM_LAnkSag_y", double* %".1416"
  %".1418" = getelementptr inbounds double, double* %"OM", i64 38
  store double              0x0, double* %".1418"
  %".1420" = getelementptr inbounds double, double* %"R", i64 108
  store double %"W_LAnkSag_00", double* %".1420"
  %".1422" = getelementptr inbounds double, double* %"R", i64 109
  store double              0x0, double* %".1422"
  %".1424" = getelementptr inbounds double, double* %"R", i64 110
  store double %"W_LAnkSag_02", double* %".1424"
  %".1426" = getelementptr inbounds double, double* %"R", i64 111
  store double              0x0, double* %".1426"
  %".1428" = getelementptr inbounds double, double* %"R", i64 112
  store double 0x3ff0000000000000, double* %".1428"
  %".1430" = getelementptr inbounds double, double* %"R", i64 113
  store double              0x0, double* %".1430"
  %".1432" = getelementptr inbounds double, double* %"R", i64 114
  store double %"W_LAnkSag_20", double* %".1432"
  %".1434" = getelementptr inbounds double, double* %"R", i64 115
  store double              0x0, double* %".1434"
  %".1436" = getelementptr inbounds double, double* %"R", i64 116
  store double %"W_LAnkSag_22", double* %".1436"
  %".1438" = getelementptr inbounds double, double* %"JdQd", i64 72
  store double %"JdQd_0_10", double* %".1438"
  %".1440" = getelementptr inbounds double, double* %"JdQd", i64 73
  store double              0x0, double* %".1440"
  %".1442" = getelementptr inbounds double, double* %"JdQd", i64 74
  store double %"JdQd_2_10", double* %".1442"
  %".1444" = getelementptr inbounds double, double* %"JdQd", i64 75
  store double              0x0, double* %".1444"
  %".1446" = getelementptr inbounds double, double* %"JdQd", i64 76
  store double              0x0, double* %".1446"
  %".1448" = getelementptr inbounds double, double* %"JdQd", i64 77
  store double              0x0, double* %".1448"
  %".1450" = getelementptr inbounds double, double* %"J", i64 648
  store double 0x3ff0000000000000, double* %".1450"
  %".1452" = getelementptr inbounds double, double* %"J", i64 667
  store double 0x3ff0000000000000, double* %".1452"
  %".1454" = getelementptr inbounds double, double* %"J", i64 650
  store double %"J_12_0_2", double* %".1454"
  %".1456" = getelementptr inbounds double, double* %"J", i64 668
  store double %"J_12_2_2", double* %".1456"
  %".1458" = getelementptr inbounds double, double* %"J", i64 686
  store double 0x3ff0000000000000, double* %".1458"
  %".1460" = getelementptr inbounds double, double* %"J", i64 654
  store double %"J_12_0_6", double* %".1460"
  %".1462" = getelementptr inbounds double, double* %"J", i64 672
  store double %"J_12_2_6", double* %".1462"
  %".1464" = getelementptr inbounds double, double* %"J", i64 690
  store double 0x3ff0000000000000, double* %".1464"
  %".1466" = getelementptr inbounds double, double* %"J", i64 655
  store double %"J_12_0_7", double* %".1466"
  %".1468" = getelementptr inbounds double, double* %"J", i64 673
  store double %"J_12_2_7", double* %".1468"
  %".1470" = getelementptr inbounds double, double* %"J", i64 691
  store double 0x3ff0000000000000, double* %".1470"
  %".1472" = getelementptr inbounds double, double* %"J", i64 656
  store double %"J_12_0_8", double* %".1472"
  %".1474" = getelementptr inbounds double, double* %"J", i64 674
  store double %"J_12_2_8", double* %".1474"
  %".1476" = getelementptr inbounds double, double* %"J", i64 692
  store double 0x3ff0000000000000, double* %".1476"
  %".1478" = getelementptr inbounds double, double* %"P", i64 39
  store double %"PT_l_ball_x", double* %".1478"
  %".1480" = getelementptr inbounds double, double* %"P", i64 40
  store double %"d_l_thigh_y", double* %".1480"
  %".1482" = getelementptr inbounds double, double* %"P", i64 41
  store double %"PT_l_ball_z", double* %".1482"
  %".1484" = getelementptr inbounds double, double* %"V", i64 39
  store double %"V_0_14", double* %".1484"
  %".1486" = getelementptr inbounds double, double* %"V", i64 40
  store double              0x0, double* %".1486"
  %".1488" = getelementptr inbounds double, double* %"V", i64 41
  store double %"V_2_14", double* %".1488"
  %".1490" = getelementptr inbounds double, double* %"OM", i64 39
  store double              0x0, double* %".1490"
  %".1492" = getelementptr inbounds double, double* %"OM", i64 40
  store double %"OM_LAnkSag_y", double* %".1492"
  %".1494" = getelementptr inbounds double, double* %"OM", i64 41
  store double              0x0, double* %".1494"
  %".1496" = getelementptr inbounds double, double* %"R", i64 117
  store double %"W_LAnkSag_00", double* %".1496"
  %".1498" = getelementptr inbounds double, double* %"R", i64 118
  store double              0x0, double* %".1498"
  %".1500" = getelementptr inbounds double, double* %"R", i64 119
  store double %"W_LAnkSag_02", double* %".1500"
  %".1502" = getelementptr inbounds double, double* %"R", i64 120
  store double              0x0, double* %".1502"
  %".1504" = getelementptr inbounds double, double* %"R", i64 121
  store double 0x3ff0000000000000, double* %".1504"
  %".1506" = getelementptr inbounds double, double* %"R", i64 122
  store double              0x0, double* %".1506"
  %".1508" = getelementptr inbounds double, double* %"R", i64 123
  store double %"W_LAnkSag_20", double* %".1508"
  %".1510" = getelementptr inbounds double, double* %"R", i64 124
  store double              0x0, double* %".1510"
  %".1512" = getelementptr inbounds double, double* %"R", i64 125
  store double %"W_LAnkSag_22", double* %".1512"
  %".1514" = getelementptr inbounds double, double* %"JdQd", i64 78
  store double %"JdQd_0_11", double* %".1514"
  %".1516" = getelementptr inbounds double, double* %"JdQd", i64 79
  store double              0x0, double* %".1516"
  %".1518" = getelementptr inbounds double, double* %"JdQd", i64 80
  store double %"JdQd_2_11", double* %".1518"
  %".1520" = getelementptr inbounds double, double* %"JdQd", i64 81
  store double              0x0, double* %".1520"
  %".1522" = getelementptr inbounds double, double* %"JdQd", i64 82
  store double              0x0, double* %".1522"
  %".1524" = getelementptr inbounds double, double* %"JdQd", i64 83
  store double              0x0, double* %".1524"
  %".1526" = getelementptr inbounds double, double* %"J", i64 702
  store double 0x3ff0000000000000, double* %".1526"
  %".1528" = getelementptr inbounds double, double* %"J", i64 721
  store double 0x3ff0000000000000, double* %".1528"
  %".1530" = getelementptr inbounds double, double* %"J", i64 704
  store double %"J_13_0_2", double* %".1530"
  %".1532" = getelementptr inbounds double, double* %"J", i64 722
  store double %"J_13_2_2", double* %".1532"
  %".1534" = getelementptr inbounds double, double* %"J", i64 740
  store double 0x3ff0000000000000, double* %".1534"
  %".1536" = getelementptr inbounds double, double* %"J", i64 708
  store double %"J_13_0_6", double* %".1536"
  %".1538" = getelementptr inbounds double, double* %"J", i64 726
  store double %"J_13_2_6", double* %".1538"
  %".1540" = getelementptr inbounds double, double* %"J", i64 744
  store double 0x3ff0000000000000, double* %".1540"
  %".1542" = getelementptr inbounds double, double* %"J", i64 709
  store double %"J_13_0_7", double* %".1542"
  %".1544" = getelementptr inbounds double, double* %"J", i64 727
  store double %"J_13_2_7", double* %".1544"
  %".1546" = getelementptr inbounds double, double* %"J", i64 745
  store double 0x3ff0000000000000, double* %".1546"
  %".1548" = getelementptr inbounds double, double* %"J", i64 710
  store double %"J_13_0_8", double* %".1548"
  %".1550" = getelementptr inbounds double, double* %"J", i64 728
  store double %"J_13_2_8", double* %".1550"
  %".1552" = getelementptr inbounds double, double* %"J", i64 746
  store double 0x3ff0000000000000, double* %".1552"
  %".1554" = getelementptr inbounds double, double* %"P", i64 42
  store double %"PT_l_sole_x", double* %".1554"
  %".1556" = getelementptr inbounds double, double* %"P", i64 43
  store double %"d_l_thigh_y", double* %".1556"
  %".1558" = getelementptr inbounds double, double* %"P", i64 44
  store double %"PT_l_sole_z", double* %".1558"
  %".1560" = getelementptr inbounds double, double* %"V", i64 42
  store double %"V_0_15", double* %".1560"
  %".1562" = getelementptr inbounds double, double* %"V", i64 43
  store double              0x0, double* %".1562"
  %".1564" = getelementptr inbounds double, double* %"V", i64 44
  store double %"V_2_15", double* %".1564"
  %".1566" = getelementptr inbounds double, double* %"OM", i64 42
  store double              0x0, double* %".1566"
  %".1568" = getelementptr inbounds double, double* %"OM", i64 43
  store double %"OM_LAnkSag_y", double* %".1568"
  %".1570" = getelementptr inbounds double, double* %"OM", i64 44
  store double              0x0, double* %".1570"
  %".1572" = getelementptr inbounds double, double* %"R", i64 126
  store double %"W_LAnkSag_00", double* %".1572"
  %".1574" = getelementptr inbounds double, double* %"R", i64 127
  store double              0x0, double* %".1574"
  %".1576" = getelementptr inbounds double, double* %"R", i64 128
  store double %"W_LAnkSag_02", double* %".1576"
  %".1578" = getelementptr inbounds double, double* %"R", i64 129
  store double              0x0, double* %".1578"
  %".1580" = getelementptr inbounds double, double* %"R", i64 130
  store double 0x3ff0000000000000, double* %".1580"
  %".1582" = getelementptr inbounds double, double* %"R", i64 131
  store double              0x0, double* %".1582"
  %".1584" = getelementptr inbounds double, double* %"R", i64 132
  store double %"W_LAnkSag_20", double* %".1584"
  %".1586" = getelementptr inbounds double, double* %"R", i64 133
  store double              0x0, double* %".1586"
  %".1588" = getelementptr inbounds double, double* %"R", i64 134
  store double %"W_LAnkSag_22", double* %".1588"
  %".1590" = getelementptr inbounds double, double* %"JdQd", i64 84
  store double %"JdQd_0_12", double* %".1590"
  %".1592" = getelementptr inbounds double, double* %"JdQd", i64 85
  store double              0x0, double* %".1592"
  %".1594" = getelementptr inbounds double, double* %"JdQd", i64 86
  store double %"JdQd_2_12", double* %".1594"
  %".1596" = getelementptr inbounds double, double* %"JdQd", i64 87
  store double              0x0, double* %".1596"
  %".1598" = getelementptr inbounds double, double* %"JdQd", i64 88
  store double              0x0, double* %".1598"
  %".1600" = getelementptr inbounds double, double* %"JdQd", i64 89
  store double              0x0, double* %".1600"
  %".1602" = getelementptr inbounds double, double* %"J", i64 756
  store double 0x3ff0000000000000, double* %".1602"
  %".1604" = getelementptr inbounds double, double* %"J", i64 775
  store double 0x3ff0000000000000, double* %".1604"
  %".1606" = getelementptr inbounds double, double* %"J", i64 758
  store double %"J_14_0_2", double* %".1606"
  %".1608" = getelementptr inbounds double, double* %"J", i64 776
  store double %"J_14_2_2", double* %".1608"
  %".1610" = getelementptr inbounds double, double* %"J", i64 794
  store double 0x3ff0000000000000, double* %".1610"
  %".1612" = getelementptr inbounds double, double* %"J", i64 762
  store double %"J_14_0_6", double* %".1612"
  %".1614" = getelementptr inbounds double, double* %"J", i64 780
  store double %"J_14_2_6", double* %".1614"
  %".1616" = getelementptr inbounds double, double* %"J", i64 798
  store double 0x3ff0000000000000, double* %".1616"
  %".1618" = getelementptr inbounds double, double* %"J", i64 763
  store double %"J_14_0_7", double* %".1618"
  %".1620" = getelementptr inbounds double, double* %"J", i64 781
  store double %"J_14_2_7", double* %".1620"
  %".1622" = getelementptr inbounds double, double* %"J", i64 799
  store double 0x3ff0000000000000, double* %".1622"
  %".1624" = getelementptr inbounds double, double* %"J", i64 764
  store double %"J_14_0_8", double* %".1624"
  %".1626" = getelementptr inbounds double, double* %"J", i64 782
  store double %"J_14_2_8", double* %".1626"
  %".1628" = getelementptr inbounds double, double* %"J", i64 800
  store double 0x3ff0000000000000, double* %".1628"
  ret void
}

declare void @"llvm.memset.p0i8.i64"(i8* %".1", i8 %".2", i64 %".3", i1 %".4")

declare double @"llvm.cos.f64"(double %".1")

declare double @"llvm.sin.f64"(double %".1")
