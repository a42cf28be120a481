; ModuleID = "mbs_human_walker_sensors_93b7c28a28bc632f"
target triple = "unknown-unknown-unknown"
target datalayout = ""

define void @"mbs_human_walker_sensors_93b7c28a28bc632f"(double* noalias %"q", double* noalias %"qd", double* noalias %"params", double* noalias %"P", double* noalias %"R", double* noalias %"V", double* noalias %"OM", double* noalias %"J", double* noalias %"JdQd") noinline nounwind
{
entry:
  %".11" = getelementptr inbounds double, double* %"q", i64 2
  %".12" = load double, double* %".11"
  %"C_FB_R2" = call double @"llvm.cos.f64"(double %".12")
  %".14" = getelementptr inbounds double, double* %"qd", i64 0
  %"qd_FB_T1" = load double, double* %".14"
  %".16" = fmul double %"C_FB_R2", %"qd_FB_T1"
  %".17" = getelementptr inbounds double, double* %"q", i64 2
  %".18" = load double, double* %".17"
  %"S_FB_R2" = call double @"llvm.sin.f64"(double %".18")
  %".20" = getelementptr inbounds double, double* %"qd", i64 1
  %"qd_FB_T3" = load double, double* %".20"
  %".22" = fmul double %"S_FB_R2", %"qd_FB_T3"
  %"V_FB_R2_x" = fsub double %".16", %".22"
  %".24" = fmul double %"C_FB_R2", %"qd_FB_T3"
  %".25" = fmul double %"S_FB_R2", %"qd_FB_T1"
  %"V_FB_R2_z" = fadd double %".24", %".25"
  %".27" = fmul double %"C_FB_R2", %"V_FB_R2_x"
  %".28" = fmul double %"S_FB_R2", %"V_FB_R2_z"
  %"V_0" = fadd double %".27", %".28"
  %".30" = fmul double %"C_FB_R2", %"V_FB_R2_z"
  %".31" = fmul double %"S_FB_R2", %"V_FB_R2_x"
  %"V_2" = fsub double %".30", %".31"
  %".33" = getelementptr inbounds double, double* %"q", i64 0
  %"q_FB_T1" = load double, double* %".33"
  %".35" = getelementptr inbounds double, double* %"params", i64 96
  %"dpt_trunk_com_z" = load double, double* %".35"
  %".37" = fmul double %"S_FB_R2", %"dpt_trunk_com_z"
  %"PT_trunk_com_x" = fadd double %"q_FB_T1", %".37"
  %".39" = getelementptr inbounds double, double* %"q", i64 1
  %"q_FB_T3" = load double, double* %".39"
  %".41" = fmul double %"C_FB_R2", %"dpt_trunk_com_z"
  %"PT_trunk_com_z" = fadd double %"q_FB_T3", %".41"
  %".43" = getelementptr inbounds double, double* %"qd", i64 2
  %"qd_FB_R2" = load double, double* %".43"
  %"WD_trunk_com_x" = fmul double %"dpt_trunk_com_z", %"qd_FB_R2"
  %".46" = fadd double %"V_FB_R2_x", %"WD_trunk_com_x"
  %".47" = fmul double %"C_FB_R2", %".46"
  %".48" = fmul double %"S_FB_R2", %"V_FB_R2_z"
  %"V_0_2" = fadd double %".47", %".48"
  %".50" = fmul double %"C_FB_R2", %"V_FB_R2_z"
  %".51" = fadd double %"V_FB_R2_x", %"WD_trunk_com_x"
  %".52" = fmul double %"S_FB_R2", %".51"
  %"V_2_2" = fsub double %".50", %".52"
  %".54" = fsub double 0x8000000000000000, %"S_FB_R2"
  %".55" = fmul double %".54", %"WD_trunk_com_x"
  %"JdQd_0" = fmul double %".55", %"qd_FB_R2"
  %".57" = fsub double 0x8000000000000000, %"C_FB_R2"
  %".58" = fmul double %".57", %"WD_trunk_com_x"
  %"JdQd_2" = fmul double %".58", %"qd_FB_R2"
  %"J_1_0_2" = fsub double %"PT_trunk_com_z", %"q_FB_T3"
  %"J_1_2_2" = fsub double %"q_FB_T1", %"PT_trunk_com_x"
  %".62" = getelementptr inbounds double, double* %"params", i64 99
  %"dpt_head_z" = load double, double* %".62"
  %".64" = fmul double %"S_FB_R2", %"dpt_head_z"
  %"PT_head_x" = fadd double %"q_FB_T1", %".64"
  %".66" = fmul double %"C_FB_R2", %"dpt_head_z"
  %"PT_head_z" = fadd double %"q_FB_T3", %".66"
  %"WD_head_x" = fmul double %"dpt_head_z", %"qd_FB_R2"
  %".69" = fadd double %"V_FB_R2_x", %"WD_head_x"
  %".70" = fmul double %"C_FB_R2", %".69"
  %".71" = fmul double %"S_FB_R2", %"V_FB_R2_z"
  %"V_0_3" = fadd double %".70", %".71"
  %".73" = fmul double %"C_FB_R2", %"V_FB_R2_z"
  %".74" = fadd double %"V_FB_R2_x", %"WD_head_x"
  %".75" = fmul double %"S_FB_R2", %".74"
  %"V_2_3" = fsub double %".73", %".75"
  %".77" = fsub double 0x8000000000000000, %"S_FB_R2"
  %".78" = fmul double %".77", %"WD_head_x"
  %"JdQd_0_2" = fmul double %".78", %"qd_FB_R2"
  %".80" = fsub double 0x8000000000000000, %"C_FB_R2"
  %".81" = fmul double %".80", %"WD_head_x"
  %"JdQd_2_2" = fmul double %".81", %"qd_FB_R2"
  %"J_2_0_2" = fsub double %"PT_head_z", %"q_FB_T3"
  %"J_2_2_2" = fsub double %"q_FB_T1", %"PT_head_x"
  %".85" = getelementptr inbounds double, double* %"q", i64 3
  %".86" = load double, double* %".85"
  %"C_RHipSag" = call double @"llvm.cos.f64"(double %".86")
  %".88" = fmul double %"C_RHipSag", %"V_FB_R2_x"
  %".89" = getelementptr inbounds double, double* %"q", i64 3
  %".90" = load double, double* %".89"
  %"S_RHipSag" = call double @"llvm.sin.f64"(double %".90")
  %".92" = fmul double %"S_RHipSag", %"V_FB_R2_z"
  %"V_RHipSag_x" = fsub double %".88", %".92"
  %".94" = fmul double %"C_RHipSag", %"V_FB_R2_z"
  %".95" = fmul double %"S_RHipSag", %"V_FB_R2_x"
  %"V_RHipSag_z" = fadd double %".94", %".95"
  %".97" = fmul double %"C_FB_R2", %"C_RHipSag"
  %".98" = fmul double %"S_FB_R2", %"S_RHipSag"
  %"W_RHipSag_00" = fsub double %".97", %".98"
  %".100" = fmul double %"C_FB_R2", %"S_RHipSag"
  %".101" = fmul double %"C_RHipSag", %"S_FB_R2"
  %"W_RHipSag_02" = fadd double %".100", %".101"
  %".103" = fmul double %"V_RHipSag_x", %"W_RHipSag_00"
  %".104" = fmul double %"V_RHipSag_z", %"W_RHipSag_02"
  %"V_0_4" = fadd double %".103", %".104"
  %".106" = fsub double 0x8000000000000000, %"C_FB_R2"
  %".107" = fmul double %".106", %"S_RHipSag"
  %".108" = fmul double %"C_RHipSag", %"S_FB_R2"
  %"W_RHipSag_20" = fsub double %".107", %".108"
  %".110" = fmul double %"C_FB_R2", %"C_RHipSag"
  %".111" = fmul double %"S_FB_R2", %"S_RHipSag"
  %"W_RHipSag_22" = fsub double %".110", %".111"
  %".113" = fmul double %"V_RHipSag_x", %"W_RHipSag_20"
  %".114" = fmul double %"V_RHipSag_z", %"W_RHipSag_22"
  %"V_2_4" = fadd double %".113", %".114"
  %".116" = getelementptr inbounds double, double* %"qd", i64 3
  %"qd_RHipSag" = load double, double* %".116"
  %"OM_RHipSag_y" = fadd double %"qd_FB_R2", %"qd_RHipSag"
  %".119" = getelementptr inbounds double, double* %"params", i64 28
  %"d_r_shank_z" = load double, double* %".119"
  %".121" = fmul double %"W_RHipSag_02", %"d_r_shank_z"
  %"P_RKneeSag_x" = fadd double %"q_FB_T1", %".121"
  %".123" = fmul double %"W_RHipSag_22", %"d_r_shank_z"
  %"P_RKneeSag_z" = fadd double %"q_FB_T3", %".123"
  %".125" = getelementptr inbounds double, double* %"q", i64 4
  %".126" = load double, double* %".125"
  %"C_RKneeSag" = call double @"llvm.cos.f64"(double %".126")
  %".128" = fmul double %"OM_RHipSag_y", %"d_r_shank_z"
  %".129" = fadd double %"V_RHipSag_x", %".128"
  %".130" = fmul double %"C_RKneeSag", %".129"
  %".131" = getelementptr inbounds double, double* %"q", i64 4
  %".132" = load double, double* %".131"
  %"S_RKneeSag" = call double @"llvm.sin.f64"(double %".132")
  %".134" = fmul double %"S_RKneeSag", %"V_RHipSag_z"
  %"V_RKneeSag_x" = fsub double %".130", %".134"
  %".136" = fmul double %"C_RKneeSag", %"V_RHipSag_z"
  %".137" = fmul double %"OM_RHipSag_y", %"d_r_shank_z"
  %".138" = fadd double %"V_RHipSag_x", %".137"
  %".139" = fmul double %"S_RKneeSag", %".138"
  %"V_RKneeSag_z" = fadd double %".136", %".139"
  %".141" = fmul double %"C_RKneeSag", %"W_RHipSag_00"
  %".142" = fmul double %"S_RKneeSag", %"W_RHipSag_02"
  %"W_RKneeSag_00" = fsub double %".141", %".142"
  %".144" = fmul double %"C_RKneeSag", %"W_RHipSag_02"
  %".145" = fmul double %"S_RKneeSag", %"W_RHipSag_00"
  %"W_RKneeSag_02" = fadd double %".144", %".145"
  %".147" = fmul double %"V_RKneeSag_x", %"W_RKneeSag_00"
  %".148" = fmul double %"V_RKneeSag_z", %"W_RKneeSag_02"
  %"V_0_5" = fadd double %".147", %".148"
  %".150" = fmul double %"C_RKneeSag", %"W_RHipSag_20"
  %".151" = fmul double %"S_RKneeSag", %"W_RHipSag_22"
  %"W_RKneeSag_20" = fsub double %".150", %".151"
  %".153" = fmul double %"C_RKneeSag", %"W_RHipSag_22"
  %".154" = fmul double %"S_RKneeSag", %"W_RHipSag_20"
  %"W_RKneeSag_22" = fadd double %".153", %".154"
  %".156" = fmul double %"V_RKneeSag_x", %"W_RKneeSag_20"
  %".157" = fmul double %"V_RKneeSag_z", %"W_RKneeSag_22"
  %"V_2_5" = fadd double %".156", %".157"
  %".159" = getelementptr inbounds double, double* %"qd", i64 4
  %"qd_RKneeSag" = load double, double* %".159"
  %"OM_RKneeSag_y" = fadd double %"OM_RHipSag_y", %"qd_RKneeSag"
  %"WR_RKneeSag_x" = fmul double %"OM_RHipSag_y", %"d_r_shank_z"
  %".163" = fmul double %"OM_RHipSag_y", %"S_RKneeSag"
  %"Ap_RKneeSag_x" = fmul double %".163", %"WR_RKneeSag_x"
  %".165" = fsub double 0x8000000000000000, %"C_RKneeSag"
  %".166" = fmul double %".165", %"OM_RHipSag_y"
  %"Ap_RKneeSag_z" = fmul double %".166", %"WR_RKneeSag_x"
  %".168" = fmul double %"Ap_RKneeSag_x", %"W_RKneeSag_00"
  %".169" = fmul double %"Ap_RKneeSag_z", %"W_RKneeSag_02"
  %"JdQd_0_3" = fadd double %".168", %".169"
  %".171" = fmul double %"Ap_RKneeSag_x", %"W_RKneeSag_20"
  %".172" = fmul double %"Ap_RKneeSag_z", %"W_RKneeSag_22"
  %"JdQd_2_3" = fadd double %".171", %".172"
  %"J_4_0_2" = fsub double %"P_RKneeSag_z", %"q_FB_T3"
  %"J_4_2_2" = fsub double %"q_FB_T1", %"P_RKneeSag_x"
  %"J_4_0_3" = fsub double %"P_RKneeSag_z", %"q_FB_T3"
  %"J_4_2_3" = fsub double %"q_FB_T1", %"P_RKneeSag_x"
  %".178" = getelementptr inbounds double, double* %"params", i64 41
  %"d_r_foot_z" = load double, double* %".178"
  %".180" = fmul double %"W_RKneeSag_02", %"d_r_foot_z"
  %"P_RAnkSag_x" = fadd double %"P_RKneeSag_x", %".180"
  %".182" = fmul double %"W_RKneeSag_22", %"d_r_foot_z"
  %"P_RAnkSag_z" = fadd double %"P_RKneeSag_z", %".182"
  %".184" = getelementptr inbounds double, double* %"q", i64 5
  %".185" = load double, double* %".184"
  %"C_RAnkSag" = call double @"llvm.cos.f64"(double %".185")
  %".187" = fmul double %"OM_RKneeSag_y", %"d_r_foot_z"
  %".188" = fadd double %"V_RKneeSag_x", %".187"
  %".189" = fmul double %"C_RAnkSag", %".188"
  %".190" = getelementptr inbounds double, double* %"q", i64 5
  %".191" = load double, double* %".190"
  %"S_RAnkSag" = call double @"llvm.sin.f64"(double %".191")
  %".193" = fmul double %"S_RAnkSag", %"V_RKneeSag_z"
  %"V_RAnkSag_x" = fsub double %".189", %".193"
  %".195" = fmul double %"C_RAnkSag", %"V_RKneeSag_z"
  %".196" = fmul double %"OM_RKneeSag_y", %"d_r_foot_z"
  %".197" = fadd double %"V_RKneeSag_x", %".196"
  %".198" = fmul double %"S_RAnkSag", %".197"
  %"V_RAnkSag_z" = fadd double %".195", %".198"
  %".200" = fmul double %"C_RAnkSag", %"W_RKneeSag_00"
  %".201" = fmul double %"S_RAnkSag", %"W_RKneeSag_02"
  %"W_RAnkSag_00" = fsub double %".200", %".201"
  %".203" = fmul double %"C_RAnkSag", %"W_RKneeSag_02"
  %".204" = fmul double %"S_RAnkSag", %"W_RKneeSag_00"
  %"W_RAnkSag_02" = fadd double %".203", %".204"
  %".206" = fmul double %"V_RAnkSag_x", %"W_RAnkSag_00"
  %".207" = fmul double %"V_RAnkSag_z", %"W_RAnkSag_02"
  %"V_0_6" = fadd double %".206", %".207"
  %".209" = fmul double %"C_RAnkSag", %"W_RKneeSag_20"
  %".210" = fmul double %"S_RAnkSag", %"W_RKneeSag_22"
  %"W_RAnkSag_20" = fsub double %".209", %".210"
  %".212" = fmul double %"C_RAnkSag", %"W_RKneeSag_22"
  %".213" = fmul double %"S_RAnkSag", %"W_RKneeSag_20"
  %"W_RAnkSag_22" = fadd double %".212", %".213"
  %".215" = fmul double %"V_RAnkSag_x", %"W_RAnkSag_20"
  %".216" = fmul double %"V_RAnkSag_z", %"W_RAnkSag_22"
  %"V_2_6" = fadd double %".215", %".216"
  %".218" = getelementptr inbounds double, double* %"qd", i64 5
  %"qd_RAnkSag" = load double, double* %".218"
  %"OM_RAnkSag_y" = fadd double %"OM_RKneeSag_y", %"qd_RAnkSag"
  %"WR_RAnkSag_x" = fmul double %"OM_RKneeSag_y", %"d_r_foot_z"
  %".222" = fmul double %"Ap_RKneeSag_x", %"C_RAnkSag"
  %".223" = fmul double %"OM_RKneeSag_y", %"WR_RAnkSag_x"
  %".224" = fsub double %"Ap_RKneeSag_z", %".223"
  %".225" = fmul double %"S_RAnkSag", %".224"
  %"Ap_RAnkSag_x" = fsub double %".222", %".225"
  %".227" = fmul double %"Ap_RKneeSag_x", %"S_RAnkSag"
  %".228" = fmul double %"OM_RKneeSag_y", %"WR_RAnkSag_x"
  %".229" = fsub double %"Ap_RKneeSag_z", %".228"
  %".230" = fmul double %"C_RAnkSag", %".229"
  %"Ap_RAnkSag_z" = fadd double %".227", %".230"
  %".232" = fmul double %"Ap_RAnkSag_x", %"W_RAnkSag_00"
  %".233" = fmul double %"Ap_RAnkSag_z", %"W_RAnkSag_02"
  %"JdQd_0_4" = fadd double %".232", %".233"
  %".235" = fmul double %"Ap_RAnkSag_x", %"W_RAnkSag_20"
  %".236" = fmul double %"Ap_RAnkSag_z", %"W_RAnkSag_22"
  %"JdQd_2_4" = fadd double %".235", %".236"
  %"J_5_0_2" = fsub double %"P_RAnkSag_z", %"q_FB_T3"
  %"J_5_2_2" = fsub double %"q_FB_T1", %"P_RAnkSag_x"
  %"J_5_0_3" = fsub double %"P_RAnkSag_z", %"q_FB_T3"
  %"J_5_2_3" = fsub double %"q_FB_T1", %"P_RAnkSag_x"
  %"J_5_0_4" = fsub double %"P_RAnkSag_z", %"P_RKneeSag_z"
  %"J_5_2_4" = fsub double %"P_RKneeSag_x", %"P_RAnkSag_x"
  %".244" = getelementptr inbounds double, double* %"params", i64 109
  %"dpt_r_heel_x" = load double, double* %".244"
  %".246" = fmul double %"W_RAnkSag_00", %"dpt_r_heel_x"
  %"PT_r_heel_x" = fadd double %"P_RAnkSag_x", %".246"
  %".248" = fmul double %"W_RAnkSag_20", %"dpt_r_heel_x"
  %"PT_r_heel_z" = fadd double %"P_RAnkSag_z", %".248"
  %".250" = fsub double 0x8000000000000000, %"OM_RAnkSag_y"
  %"WD_r_heel_z" = fmul double %".250", %"dpt_r_heel_x"
  %".252" = fmul double %"V_RAnkSag_x", %"W_RAnkSag_00"
  %".253" = fadd double %"V_RAnkSag_z", %"WD_r_heel_z"
  %".254" = fmul double %"W_RAnkSag_02", %".253"
  %"V_0_7" = fadd double %".252", %".254"
  %".256" = fmul double %"V_RAnkSag_x", %"W_RAnkSag_20"
  %".257" = fadd double %"V_RAnkSag_z", %"WD_r_heel_z"
  %".258" = fmul double %"W_RAnkSag_22", %".257"
  %"V_2_7" = fadd double %".256", %".258"
  %".260" = fmul double %"Ap_RAnkSag_z", %"W_RAnkSag_02"
  %".261" = fmul double %"OM_RAnkSag_y", %"WD_r_heel_z"
  %".262" = fadd double %"Ap_RAnkSag_x", %".261"
  %".263" = fmul double %"W_RAnkSag_00", %".262"
  %"JdQd_0_5" = fadd double %".260", %".263"
  %".265" = fmul double %"Ap_RAnkSag_z", %"W_RAnkSag_22"
  %".266" = fmul double %"OM_RAnkSag_y", %"WD_r_heel_z"
  %".267" = fadd double %"Ap_RAnkSag_x", %".266"
  %".268" = fmul double %"W_RAnkSag_20", %".267"
  %"JdQd_2_5" = fadd double %".265", %".268"
  %"J_6_0_2" = fsub double %"PT_r_heel_z", %"q_FB_T3"
  %"J_6_2_2" = fsub double %"q_FB_T1", %"PT_r_heel_x"
  %"J_6_0_3" = fsub double %"PT_r_heel_z", %"q_FB_T3"
  %"J_6_2_3" = fsub double %"q_FB_T1", %"PT_r_heel_x"
  %"J_6_0_4" = fsub double %"PT_r_heel_z", %"P_RKneeSag_z"
  %"J_6_2_4" = fsub double %"P_RKneeSag_x", %"PT_r_heel_x"
  %"J_6_0_5" = fsub double %"PT_r_heel_z", %"P_RAnkSag_z"
  %"J_6_2_5" = fsub double %"P_RAnkSag_x", %"PT_r_heel_x"
  %".278" = getelementptr inbounds double, double* %"params", i64 112
  %"dpt_r_ball_x" = load double, double* %".278"
  %".280" = fmul double %"W_RAnkSag_00", %"dpt_r_ball_x"
  %"PT_r_ball_x" = fadd double %"P_RAnkSag_x", %".280"
  %".282" = fmul double %"W_RAnkSag_20", %"dpt_r_ball_x"
  %"PT_r_ball_z" = fadd double %"P_RAnkSag_z", %".282"
  %".284" = fsub double 0x8000000000000000, %"OM_RAnkSag_y"
  %"WD_r_ball_z" = fmul double %".284", %"dpt_r_ball_x"
  %".286" = fmul double %"V_RAnkSag_x", %"W_RAnkSag_00"
  %".287" = fadd double %"V_RAnkSag_z", %"WD_r_ball_z"
  %".288" = fmul double %"W_RAnkSag_02", %".287"
  %"V_0_8" = fadd double %".286", %".288"
  %".290" = fmul double %"V_RAnkSag_x", %"W_RAnkSag_20"
  %".291" = fadd double %"V_RAnkSag_z", %"WD_r_ball_z"
  %".292" = fmul double %"W_RAnkSag_22", %".291"
  %"V_2_8" = fadd double %".290", %".292"
  %".294" = fmul double %"Ap_RAnkSag_z", %"W_RAnkSag_02"
  %".295" = fmul double %"OM_RAnkSag_y", %"WD_r_ball_z"
  %".296" = fadd double %"Ap_RAnkSag_x", %".295"
  %".297" = fmul double %"W_RAnkSag_00", %".296"
  %"JdQd_0_6" = fadd double %".294", %".297"
  %".299" = fmul double %"Ap_RAnkSag_z", %"W_RAnkSag_22"
  %".300" = fmul double %"OM_RAnkSag_y", %"WD_r_ball_z"
  %".301" = fadd double %"Ap_RAnkSag_x", %".300"
  %".302" = fmul double %"W_RAnkSag_20", %".301"
  %"JdQd_2_6" = fadd double %".299", %".302"
  %"J_7_0_2" = fsub double %"PT_r_ball_z", %"q_FB_T3"
  %"J_7_2_2" = fsub double %"q_FB_T1", %"PT_r_ball_x"
  %"J_7_0_3" = fsub double %"PT_r_ball_z", %"q_FB_T3"
  %"J_7_2_3" = fsub double %"q_FB_T1", %"PT_r_ball_x"
  %"J_7_0_4" = fsub double %"PT_r_ball_z", %"P_RKneeSag_z"
  %"J_7_2_4" = fsub double %"P_RKneeSag_x", %"PT_r_ball_x"
  %"J_7_0_5" = fsub double %"PT_r_ball_z", %"P_RAnkSag_z"
  %"J_7_2_5" = fsub double %"P_RAnkSag_x", %"PT_r_ball_x"
  %".312" = getelementptr inbounds double, double* %"params", i64 115
  %"dpt_r_sole_x" = load double, double* %".312"
  %".314" = fmul double %"W_RAnkSag_00", %"dpt_r_sole_x"
  %"PT_r_sole_x" = fadd double %"P_RAnkSag_x", %".314"
  %".316" = fmul double %"W_RAnkSag_20", %"dpt_r_sole_x"
  %"PT_r_sole_z" = fadd double %"P_RAnkSag_z", %".316"
  %".318" = fsub double 0x8000000000000000, %"OM_RAnkSag_y"
  %"WD_r_sole_z" = fmul double %".318", %"dpt_r_sole_x"
  %".320" = fmul double %"V_RAnkSag_x", %"W_RAnkSag_00"
  %".321" = fadd double %"V_RAnkSag_z", %"WD_r_sole_z"
  %".322" = fmul double %"W_RAnkSag_02", %".321"
  %"V_0_9" = fadd double %".320", %".322"
  %".324" = fmul double %"V_RAnkSag_x", %"W_RAnkSag_20"
  %".325" = fadd double %"V_RAnkSag_z", %"WD_r_sole_z"
  %".326" = fmul double %"W_RAnkSag_22", %".325"
  %"V_2_9" = fadd double %".324", %".326"
  %".328" = fmul double %"Ap_RAnkSag_z", %"W_RAnkSag_02"
  %".329" = fmul double %"OM_RAnkSag_y", %"WD_r_sole_z"
  %".330" = fadd double %"Ap_RAnkSag_x", %".329"
  %".331" = fmul double %"W_RAnkSag_00", %".330"
  %"JdQd_0_7" = fadd double %".328", %".331"
  %".333" = fmul double %"Ap_RAnkSag_z", %"W_RAnkSag_22"
  %".334" = fmul double %"OM_RAnkSag_y", %"WD_r_sole_z"
  %".335" = fadd double %"Ap_RAnkSag_x", %".334"
  %".336" = fmul double %"W_RAnkSag_20", %".335"
  %"JdQd_2_7" = fadd double %".333", %".336"
  %"J_8_0_2" = fsub double %"PT_r_sole_z", %"q_FB_T3"
  %"J_8_2_2" = fsub double %"q_FB_T1", %"PT_r_sole_x"
  %"J_8_0_3" = fsub double %"PT_r_sole_z", %"q_FB_T3"
  %"J_8_2_3" = fsub double %"q_FB_T1", %"PT_r_sole_x"
  %"J_8_0_4" = fsub double %"PT_r_sole_z", %"P_RKneeSag_z"
  %"J_8_2_4" = fsub double %"P_RKneeSag_x", %"PT_r_sole_x"
  %"J_8_0_5" = fsub double %"PT_r_sole_z", %"P_RAnkSag_z"
  %"J_8_2_5" = fsub double %"P_RAnkSag_x", %"PT_r_sole_x"
  %".346" = getelementptr inbounds double, double* %"q", i64 6
  %".347" = load double, double* %".346"
  %"C_LHipSag" = call double @"llvm.cos.f64"(double %".347")
  %".349" = fmul double %"C_LHipSag", %"V_FB_R2_x"
  %".350" = getelementptr inbounds double, double* %"q", i64 6
  %".351" = load double, double* %".350"
  %"S_LHipSag" = call double @"llvm.sin.f64"(double %".351")
  %".353" = fmul double %"S_LHipSag", %"V_FB_R2_z"
  %"V_LHipSag_x" = fsub double %".349", %".353"
  %".355" = fmul double %"C_LHipSag", %"V_FB_R2_z"
  %".356" = fmul double %"S_LHipSag", %"V_FB_R2_x"
  %"V_LHipSag_z" = fadd double %".355", %".356"
  %".358" = fmul double %"C_FB_R2", %"C_LHipSag"
  %".359" = fmul double %"S_FB_R2", %"S_LHipSag"
  %"W_LHipSag_00" = fsub double %".358", %".359"
  %".361" = fmul double %"C_FB_R2", %"S_LHipSag"
  %".362" = fmul double %"C_LHipSag", %"S_FB_R2"
  %"W_LHipSag_02" = fadd double %".361", %".362"
  %".364" = fmul double %"V_LHipSag_x", %"W_LHipSag_00"
  %".365" = fmul double %"V_LHipSag_z", %"W_LHipSag_02"
  %"V_0_10" = fadd double %".364", %".365"
  %".367" = fsub double 0x8000000000000000, %"C_FB_R2"
  %".368" = fmul double %".367", %"S_LHipSag"
  %".369" = fmul double %"C_LHipSag", %"S_FB_R2"
  %"W_LHipSag_20" = fsub double %".368", %".369"
  %".371" = fmul double %"C_FB_R2", %"C_LHipSag"
  %".372" = fmul double %"S_FB_R2", %"S_LHipSag"
  %"W_LHipSag_22" = fsub double %".371", %".372"
  %".374" = fmul double %"V_LHipSag_x", %"W_LHipSag_20"
  %".375" = fmul double %"V_LHipSag_z", %"W_LHipSag_22"
  %"V_2_10" = fadd double %".374", %".375"
  %".377" = getelementptr inbounds double, double* %"qd", i64 6
  %"qd_LHipSag" = load double, double* %".377"
  %"OM_LHipSag_y" = fadd double %"qd_FB_R2", %"qd_LHipSag"
  %".380" = getelementptr inbounds double, double* %"params", i64 67
  %"d_l_shank_z" = load double, double* %".380"
  %".382" = fmul double %"W_LHipSag_02", %"d_l_shank_z"
  %"P_LKneeSag_x" = fadd double %"q_FB_T1", %".382"
  %".384" = fmul double %"W_LHipSag_22", %"d_l_shank_z"
  %"P_LKneeSag_z" = fadd double %"q_FB_T3", %".384"
  %".386" = getelementptr inbounds double, double* %"q", i64 7
  %".387" = load double, double* %".386"
  %"C_LKneeSag" = call double @"llvm.cos.f64"(double %".387")
  %".389" = fmul double %"OM_LHipSag_y", %"d_l_shank_z"
  %".390" = fadd double %"V_LHipSag_x", %".389"
  %".391" = fmul double %"C_LKneeSag", %".390"
  %".392" = getelementptr inbounds double, double* %"q", i64 7
  %".393" = load double, double* %".392"
  %"S_LKneeSag" = call double @"llvm.sin.f64"(double %".393")
  %".395" = fmul double %"S_LKneeSag", %"V_LHipSag_z"
  %"V_LKneeSag_x" = fsub double %".391", %".395"
  %".397" = fmul double %"C_LKneeSag", %"V_LHipSag_z"
  %".398" = fmul double %"OM_LHipSag_y", %"d_l_shank_z"
  %".399" = fadd double %"V_LHipSag_x", %".398"
  %".400" = fmul double %"S_LKneeSag", %".399"
  %"V_LKneeSag_z" = fadd double %".397", %".400"
  %".402" = fmul double %"C_LKneeSag", %"W_LHipSag_00"
  %".403" = fmul double %"S_LKneeSag", %"W_LHipSag_02"
  %"W_LKneeSag_00" = fsub double %".402", %".403"
  %".405" = fmul double %"C_LKneeSag", %"W_LHipSag_02"
  %".406" = fmul double %"S_LKneeSag", %"W_LHipSag_00"
  %"W_LKneeSag_02" = fadd double %".405", %".406"
  %".408" = fmul double %"V_LKneeSag_x", %"W_LKneeSag_00"
  %".409" = fmul double %"V_LKneeSag_z", %"W_LKneeSag_02"
  %"V_0_11" = fadd double %".408", %".409"
  %".411" = fmul double %"C_LKneeSag", %"W_LHipSag_20"
  %".412" = fmul double %"S_LKneeSag", %"W_LHipSag_22"
  %"W_LKneeSag_20" = fsub double %".411", %".412"
  %".414" = fmul double %"C_LKneeSag", %"W_LHipSag_22"
  %".415" = fmul double %"S_LKneeSag", %"W_LHipSag_20"
  %"W_LKneeSag_22" = fadd double %".414", %".415"
  %".417" = fmul double %"V_LKneeSag_x", %"W_LKneeSag_20"
  %".418" = fmul double %"V_LKneeSag_z", %"W_LKneeSag_22"
  %"V_2_11" = fadd double %".417", %".418"
  %".420" = getelementptr inbounds double, double* %"qd", i64 7
  %"qd_LKneeSag" = load double, double* %".420"
  %"OM_LKneeSag_y" = fadd double %"OM_LHipSag_y", %"qd_LKneeSag"
  %"WR_LKneeSag_x" = fmul double %"OM_LHipSag_y", %"d_l_shank_z"
  %".424" = fmul double %"OM_LHipSag_y", %"S_LKneeSag"
  %"Ap_LKneeSag_x" = fmul double %".424", %"WR_LKneeSag_x"
  %".426" = fsub double 0x8000000000000000, %"C_LKneeSag"
  %".427" = fmul double %".426", %"OM_LHipSag_y"
  %"Ap_LKneeSag_z" = fmul double %".427", %"WR_LKneeSag_x"
  %".429" = fmul double %"Ap_LKneeSag_x", %"W_LKneeSag_00"
  %".430" = fmul double %"Ap_LKneeSag_z", %"W_LKneeSag_02"
  %"JdQd_0_8" = fadd double %".429", %".430"
  %".432" = fmul double %"Ap_LKneeSag_x", %"W_LKneeSag_20"
  %".433" = fmul double %"Ap_LKneeSag_z", %"W_LKneeSag_22"
  %"JdQd_2_8" = fadd double %".432", %".433"
  %"J_10_0_2" = fsub double %"P_LKneeSag_z", %"q_FB_T3"
  %"J_10_2_2" = fsub double %"q_FB_T1", %"P_LKneeSag_x"
  %"J_10_0_6" = fsub double %"P_LKneeSag_z", %"q_FB_T3"
  %"J_10_2_6" = fsub double %"q_FB_T1", %"P_LKneeSag_x"
  %".439" = getelementptr inbounds double, double* %"params", i64 80
  %"d_l_foot_z" = load double, double* %".439"
  %".441" = fmul double %"W_LKneeSag_02", %"d_l_foot_z"
  %"P_LAnkSag_x" = fadd double %"P_LKneeSag_x", %".441"
  %".443" = fmul double %"W_LKneeSag_22", %"d_l_foot_z"
  %"P_LAnkSag_z" = fadd double %"P_LKneeSag_z", %".443"
  %".445" = getelementptr inbounds double, double* %"q", i64 8
  %".446" = load double, double* %".445"
  %"C_LAnkSag" = call double @"llvm.cos.f64"(double %".446")
  %".448" = fmul double %"OM_LKneeSag_y", %"d_l_foot_z"
  %".449" = fadd double %"V_LKneeSag_x", %".448"
  %".450" = fmul double %"C_LAnkSag", %".449"
  %".451" = getelementptr inbounds double, double* %"q", i64 8
  %".452" = load double, double* %".451"
  %"S_LAnkSag" = call double @"llvm.sin.f64"(double %".452")
  %".454" = fmul double %"S_LAnkSag", %"V_LKneeSag_z"
  %"V_LAnkSag_x" = fsub double %".450", %".454"
  %".456" = fmul double %"C_LAnkSag", %"V_LKneeSag_z"
  %".457" = fmul double %"OM_LKneeSag_y", %"d_l_foot_z"
  %".458" = fadd double %"V_LKneeSag_x", %".457"
  %".459" = fmul double %"S_LAnkSag", %".458"
  %"V_LAnkSag_z" = fadd double %".456", %".459"
  %".461" = fmul double %"C_LAnkSag", %"W_LKneeSag_00"
  %".462" = fmul double %"S_LAnkSag", %"W_LKneeSag_02"
  %"W_LAnkSag_00" = fsub double %".461", %".462"
  %".464" = fmul double %"C_LAnkSag", %"W_LKneeSag_02"
  %".465" = fmul double %"S_LAnkSag", %"W_LKneeSag_00"
  %"W_LAnkSag_02" = fadd double %".464", %".465"
  %".467" = fmul double %"V_LAnkSag_x", %"W_LAnkSag_00"
  %".468" = fmul double %"V_LAnkSag_z", %"W_LAnkSag_02"
  %"V_0_12" = fadd double %".467", %".468"
  %".470" = fmul double %"C_LAnkSag", %"W_LKneeSag_20"
  %".471" = fmul double %"S_LAnkSag", %"W_LKneeSag_22"
  %"W_LAnkSag_20" = fsub double %".470", %".471"
  %".473" = fmul double %"C_LAnkSag", %"W_LKneeSag_22"
  %".474" = fmul double %"S_LAnkSag", %"W_LKneeSag_20"
  %"W_LAnkSag_22" = fadd double %".473", %".474"
  %".476" = fmul double %"V_LAnkSag_x", %"W_LAnkSag_20"
  %".477" = fmul double %"V_LAnkSag_z", %"W_LAnkSag_22"
  %"V_2_12" = fadd double %".476", %".477"
  %".479" = getelementptr inbounds double, double* %"qd", i64 8
  %"qd_LAnkSag" = load double, double* %".479"
  %"OM_LAnkSag_y" = fadd double %"OM_LKneeSag_y", %"qd_LAnkSag"
  %"WR_LAnkSag_x" = fmul double %"OM_LKneeSag_y", %"d_l_foot_z"
  %".483" = fmul double %"Ap_LKneeSag_x", %"C_LAnkSag"
  %".484" = fmul double %"OM_LKneeSag_y", %"WR_LAnkSag_x"
  %".485" = fsub double %"Ap_LKneeSag_z", %".484"
  %".486" = fmul double %"S_LAnkSag", %".485"
  %"Ap_LAnkSag_x" = fsub double %".483", %".486"
  %".488" = fmul double %"Ap_LKneeSag_x", %"S_LAnkSag"
  %".489" = fmul double %"OM_LKneeSag_y", %"WR_LAnkSag_x"
  %".490" = fsub double %"Ap_LKneeSag_z", %".489"
  %".491" = fmul double %"C_LAnkSag", %".490"
  %"Ap_LAnkSag_z" = fadd double %".488", %".491"
  %".493" = fmul double %"Ap_LAnkSag_x", %"W_LAnkSag_00"
  %".494" = fmul double %"Ap_LAnkSag_z", %"W_LAnkSag_02"
  %"JdQd_0_9" = fadd double %".493", %".494"
  %".496" = fmul double %"Ap_LAnkSag_x", %"W_LAnkSag_20"
  %".497" = fmul double %"Ap_LAnkSag_z", %"W_LAnkSag_22"
  %"JdQd_2_9" = fadd double %".496", %".497"
  %"J_11_0_2" = fsub double %"P_LAnkSag_z", %"q_FB_T3"
  %"J_11_2_2" = fsub double %"q_FB_T1", %"P_LAnkSag_x"
  %"J_11_0_6" = fsub double %"P_LAnkSag_z", %"q_FB_T3"
  %"J_11_2_6" = fsub double %"q_FB_T1", %"P_LAnkSag_x"
  %"J_11_0_7" = fsub double %"P_LAnkSag_z", %"P_LKneeSag_z"
  %"J_11_2_7" = fsub double %"P_LKneeSag_x", %"P_LAnkSag_x"
  %".505" = getelementptr inbounds double, double* %"params", i64 127
  %"dpt_l_heel_x" = load double, double* %".505"
  %".507" = fmul double %"W_LAnkSag_00", %"dpt_l_heel_x"
  %"PT_l_heel_x" = fadd double %"P_LAnkSag_x", %".507"
  %".509" = fmul double %"W_LAnkSag_20", %"dpt_l_heel_x"
  %"PT_l_heel_z" = fadd double %"P_LAnkSag_z", %".509"
  %".511" = fsub double 0x8000000000000000, %"OM_LAnkSag_y"
  %"WD_l_heel_z" = fmul double %".511", %"dpt_l_heel_x"
  %".513" = fmul double %"V_LAnkSag_x", %"W_LAnkSag_00"
  %".514" = fadd double %"V_LAnkSag_z", %"WD_l_heel_z"
  %".515" = fmul double %"W_LAnkSag_02", %".514"
  %"V_0_13" = fadd double %".513", %".515"
  %".517" = fmul double %"V_LAnkSag_x", %"W_LAnkSag_20"
  %".518" = fadd double %"V_LAnkSag_z", %"WD_l_heel_z"
  %".519" = fmul double %"W_LAnkSag_22", %".518"
  %"V_2_13" = fadd double %".517", %".519"
  %".521" = fmul double %"Ap_LAnkSag_z", %"W_LAnkSag_02"
  %".522" = fmul double %"OM_LAnkSag_y", %"WD_l_heel_z"
  %".523" = fadd double %"Ap_LAnkSag_x", %".522"
  %".524" = fmul double %"W_LAnkSag_00", %".523"
  %"JdQd_0_10" = fadd double %".521", %".524"
  %".526" = fmul double %"Ap_LAnkSag_z", %"W_LAnkSag_22"
  %".527" = fmul double %"OM_LAnkSag_y", %"WD_l_heel_z"
  %".528" = fadd double %"Ap_LAnkSag_x", %".527"
  %".529" = fmul double %"W_LAnkSag_20", %".528"
  %"JdQd_2_10" = fadd double %".526", %".529"
  %"J_12_0_2" = fsub double %"PT_l_heel_z", %"q_FB_T3"
  %"J_12_2_2" = fsub double %"q_FB_T1", %"PT_l_heel_x"
  %"J_12_0_6" = fsub double %"PT_l_heel_z", %"q_FB_T3"
  %"J_12_2_6" = fsub double %"q_FB_T1", %"PT_l_heel_x"
  %"J_12_0_7" = fsub double %"PT_l_heel_z", %"P_LKneeSag_z"
  %"J_12_2_7" = fsub double %"P_LKneeSag_x", %"PT_l_heel_x"
  %"J_12_0_8" = fsub double %"PT_l_heel_z", %"P_LAnkSag_z"
  %"J_12_2_8" = fsub double %"P_LAnkSag_x", %"PT_l_heel_x"
  %".539" = getelementptr inbounds double, double* %"params", i64 130
  %"dpt_l_ball_x" = load double, double* %".539"
  %".541" = fmul double %"W_LAnkSag_00", %"dpt_l_ball_x"
  %"PT_l_ball_x" = fadd double %"P_LAnkSag_x", %".541"
  %".543" = fmul double %"W_LAnkSag_20", %"dpt_l_ball_x"
  %"PT_l_ball_z" = fadd double %"P_LAnkSag_z", %".543"
  %".545" = fsub double 0x8000000000000000, %"OM_LAnkSag_y"
  %"WD_l_ball_z" = fmul double %".545", %"dpt_l_ball_x"
  %".547" = fmul double %"V_LAnkSag_x", %"W_LAnkSag_00"
  %".548" = fadd double %"V_LAnkSag_z", %"WD_l_ball_z"
  %".549" = fmul double %"W_LAnkSag_02", %".548"
  %"V_0_14" = fadd double %".547", %".549"
  %".551" = fmul double %"V_LAnkSag_x", %"W_LAnkSag_20"
  %".552" = fadd double %"V_LAnkSag_z", %"WD_l_ball_z"
  %".553" = fmul double %"W_LAnkSag_22", %".552"
  %"V_2_14" = fadd double %".551", %".553"
  %".555" = fmul double %"Ap_LAnkSag_z", %"W_LAnkSag_02"
  %".556" = fmul double %"OM_LAnkSag_y", %"WD_l_ball_z"
  %".557" = fadd double %"Ap_LAnkSag_x", %".556"
  %".558" = fmul double %"W_LAnkSag_00", %".557"
  %"JdQd_0_11" = fadd double %".555", %".558"
  %".560" = fmul double %"Ap_LAnkSag_z", %"W_LAnkSag_22"
  %".561" = fmul double %"OM_LAnkSag_y", %"WD_l_ball_z"
  %".562" = fadd double %"Ap_LAnkSag_x", %".561"
  %".563" = fmul double %"W_LAnkSag_20", %".562"
  %"JdQd_2_11" = fadd double %".560", %".563"
  %"J_13_0_2" = fsub double %"PT_l_ball_z", %"q_FB_T3"
  %"J_13_2_2" = fsub double %"q_FB_T1", %"PT_l_ball_x"
  %"J_13_0_6" = fsub double %"PT_l_ball_z", %"q_FB_T3"
  %"J_13_2_6" = fsub double %"q_FB_T1", %"PT_l_ball_x"
  %"J_13_0_7" = fsub double %"PT_l_ball_z", %"P_LKneeSag_z"
  %"J_13_2_7" = fsub double %"P_LKneeSag_x", %"PT_l_ball_x"
  %"J_13_0_8" = fsub double %"PT_l_ball_z", %"P_LAnkSag_z"
  %"J_13_2_8" = fsub double %"P_LAnkSag_x", %"PT_l_ball_x"
  %".573" = getelementptr inbounds double, double* %"params", i64 133
  %"dpt_l_sole_x" = load double, double* %".573"
  %".575" = fmul double %"W_LAnkSag_00", %"dpt_l_sole_x"
  %"PT_l_sole_x" = fadd double %"P_LAnkSag_x", %".575"
  %".577" = fmul double %"W_LAnkSag_20", %"dpt_l_sole_x"
  %"PT_l_sole_z" = fadd double %"P_LAnkSag_z", %".577"
  %".579" = fsub double 0x8000000000000000, %"OM_LAnkSag_y"
  %"WD_l_sole_z" = fmul double %".579", %"dpt_l_sole_x"
  %".581" = fmul double %"V_LAnkSag_x", %"W_LAnkSag_00"
  %".582" = fadd double %"V_LAnkSag_z", %"WD_l_sole_z"
  %".583" = fmul double %"W_LAnkSag_02", %".582"
  %"V_0_15" = fadd double %".581", %".583"
  %".585" = fmul double %"V_LAnkSag_x", %"W_LAnkSag_20"
  %".586" = fadd double %"V_LAnkSag_z", %"WD_l_sole_z"
  %".587" = fmul double %"W_LAnkSag_22", %".586"
  %"V_2_15" = fadd double %".585", %".587"
  %".589" = fmul double %"Ap_LAnkSag_z", %"W_LAnkSag_02"
  %".590" = fmul double %"OM_LAnkSag_y", %"WD_l_sole_z"
  %".591" = fadd double %"Ap_LAnkSag_x", %".590"
  %".592" = fmul double %"W_LAnkSag_00", %".591"
  %"JdQd_0_12" = fadd double %".589", %".592"
  %".594" = fmul double %"Ap_LAnkSag_z", %"W_LAnkSag_22"
  %".595" = fmul double %"OM_LAnkSag_y", %"WD_l_sole_z"
  %".596" = fadd double %"Ap_LAnkSag_x", %".595"
  %".597" = fmul double %"W_LAnkSag_20", %".596"
  %"JdQd_2_12" = fadd double %".594", %".597"
  %"J_14_0_2" = fsub double %"PT_l_sole_z", %"q_FB_T3"
  %"J_14_2_2" = fsub double %"q_FB_T1", %"PT_l_sole_x"
  %"J_14_0_6" = fsub double %"PT_l_sole_z", %"q_FB_T3"
  %"J_14_2_6" = fsub double %"q_FB_T1", %"PT_l_sole_x"
  %"J_14_0_7" = fsub double %"PT_l_sole_z", %"P_LKneeSag_z"
  %"J_14_2_7" = fsub double %"P_LKneeSag_x", %"PT_l_sole_x"
  %"J_14_0_8" = fsub double %"PT_l_sole_z", %"P_LAnkSag_z"
  %"J_14_2_8" = fsub double %"P_LAnkSag_x", %"PT_l_sole_x"
  %".607" = fsub double 0x8000000000000000, %"S_FB_R2"
  %".608" = fsub double 0x8000000000000000, %"S_FB_R2"
  %".609" = fsub double 0x8000000000000000, %"S_FB_R2"
  %".610" = getelementptr inbounds double, double* %"params", i64 14
  %"d_r_thigh_y" = load double, double* %".610"
  %".612" = getelementptr inbounds double, double* %"params", i64 53
  %"d_l_thigh_y" = load double, double* %".612"
  %".614" = getelementptr inbounds double, double* %"P", i64 0
  store double %"q_FB_T1", double* %".614"
  %".616" = getelementptr inbounds double, double* %"P", i64 1
  store double              0x0, double* %".616"
  %".618" = getelementptr inbounds double, double* %"P", i64 2
  store double %"q_FB_T3", double* %".618"
  %".620" = getelementptr inbounds double, double* %"V", i64 0
  store double %"V_0", double* %".620"
  %".622" = getelementptr inbounds double, double* %"V", i64 1
  store double              0x0, double* %".622"
  %".624" = getelementptr inbounds double, double* %"V", i64 2
  store double %"V_2", double* %".624"
  %".626" = getelementptr inbounds double, double* %"OM", i64 0
  store double              0x0, double* %".626"
  %".628" = getelementptr inbounds double, double* %"OM", i64 1
  store double %"qd_FB_R2", double* %".628"
  %".630" = getelementptr inbounds double, double* %"OM", i64 2
  store double              0x0, double* %".630"
  %".632" = getelementptr inbounds double, double* %"R", i64 0
  store double %"C_FB_R2", double* %".632"
  %".634" = getelementptr inbounds double, double* %"R", i64 1
  store double              0x0, double* %".634"
  %".636" = getelementptr inbounds double, double* %"R", i64 2
  store double %"S_FB_R2", double* %".636"
  %".638" = getelementptr inbounds double, double* %"R", i64 3
  store double              0x0, double* %".638"
  %".640" = getelementptr inbounds double, double* %"R", i64 4
  store double 0x3ff0000000000000, double* %".640"
  %".642" = getelementptr inbounds double, double* %"R", i64 5
  store double              0x0, double* %".642"
  %".644" = getelementptr inbounds double, double* %"R", i64 6
  store double %".607", double* %".644"
  %".646" = getelementptr inbounds double, double* %"R", i64 7
  store double              0x0, double* %".646"
  %".648" = getelementptr inbounds double, double* %"R", i64 8
  store double %"C_FB_R2", double* %".648"
  %".650" = getelementptr inbounds double, double* %"JdQd", i64 0
  store double              0x0, double* %".650"
  %".652" = getelementptr inbounds double, double* %"JdQd", i64 1
  store double              0x0, double* %".652"
  %".654" = getelementptr inbounds double, double* %"JdQd", i64 2
  store double              0x0, double* %".654"
  %".656" = getelementptr inbounds double, double* %"JdQd", i64 3
  store double              0x0, double* %".656"
  %".658" = getelementptr inbounds double, double* %"JdQd", i64 4
  store double              0x0, double* %".658"
  %".660" = getelementptr inbounds double, double* %"JdQd", i64 5
  store double              0x0, double* %".660"
  %".662" = getelementptr inbounds double, double* %"J", i64 0
  store double 0x3ff0000000000000, double* %".662"
  %".664" = getelementptr inbounds double, double* %"J", i64 19
  store double 0x3ff0000000000000, double* %".664"
  %".666" = getelementptr inbounds double, double* %"J", i64 38
  store double 0x3ff0000000000000, double* %".666"
  %".668" = getelementptr inbounds double, double* %"P", i64 3
  store double %"PT_trunk_com_x", double* %".668"
  %".670" = getelementptr inbounds double, double* %"P", i64 4
  store double              0x0, double* %".670"
  %".672" = getelementptr inbounds double, double* %"P", i64 5
  store double %"PT_trunk_com_z", double* %".672"
  %".674" = getelementptr inbounds double, double* %"V", i64 3
  store double %"V_0_2", double* %".674"
  %".676" = getelementptr inbounds double, double* %"V", i64 4
  store double              0x0, double* %".676"
  %".678" = getelementptr inbounds double, double* %"V", i64 5
  store double %"V_2_2", double* %".678"
  %".680" = getelementptr inbounds double, double* %"OM", i64 3
  store double              0x0, double* %".680"
  %".682" = getelementptr inbounds double, double* %"OM", i64 4
  store double %"qd_FB_R2", double* %".682"
  %".684" = getelementptr inbounds double, double* %"OM", i64 5
  store double              0x0, double* %".684"
  %".686" = getelementptr inbounds double, double* %"R", i64 9
  store double %"C_FB_R2", double* %".686"
  %".688" = getelementptr inbounds double, double* %"R", i64 10
  store double              0x0, double* %".688"
  %".690" = getelementptr inbounds double, double* %"R", i64 11
  store double %"S_FB_R2", double* %".690"
  %".692" = getelementptr inbounds double, double* %"R", i64 12
  store double              0x0, double* %".692"
  %".694" = getelementptr inbounds double, double* %"R", i64 13
  store double 0x3ff0000000000000, double* %".694"
  %".696" = getelementptr inbounds double, double* %"R", i64 14
  store double              0x0, double* %".696"
  %".698" = getelementptr inbounds double, double* %"R", i64 15
  store double %".608", double* %".698"
  %".700" = getelementptr inbounds double, double* %"R", i64 16
  store double              0x0, double* %".700"
  %".702" = getelementptr inbounds double, double* %"R", i64 17
  store double %"C_FB_R2", double* %".702"
  %".704" = getelementptr inbounds double, double* %"JdQd", i64 6
  store double %"JdQd_0", double* %".704"
  %".706" = getelementptr inbounds double, double* %"JdQd", i64 7
  store double              0x0, double* %".706"
  %".708" = getelementptr inbounds double, double* %"JdQd", i64 8
  store double %"JdQd_2", double* %".708"
  %".710" = getelementptr inbounds double, double* %"JdQd", i64 9
  store double              0x0, double* %".710"
  %".712" = getelementptr inbounds double, double* %"JdQd", i64 10
  store double              0x0, double* %".712"
  %".714" = getelementptr inbounds double, double* %"JdQd", i64 11
  store double              0x0, double* %".714"
  %".716" = getelementptr inbounds double, double* %"J", i64 54
  store double 0x3ff0000000000000, double* %".716"
  %".718" = getelementptr inbounds double, double* %"J", i64 73
  store double 0x3ff0000000000000, double* %".718"
  %".720" = getelementptr inbounds double, double* %"J", i64 56
  store double %"J_1_0_2", double* %".720"
  %".722" = getelementptr inbounds double, double* %"J", i64 74
  store double %"J_1_2_2", double* %".722"
  %".724" = getelementptr inbounds double, double* %"J", i64 92
  store double 0x3ff0000000000000, double* %".724"
  %".726" = getelementptr inbounds double, double* %"P", i64 6
  store double %"PT_head_x", double* %".726"
  %".728" = getelementptr inbounds double, double* %"P", i64 7
  store double              0x0, double* %".728"
  %".730" = getelementptr inbounds double, double* %"P", i64 8
  store double %"PT_head_z", double* %".730"
  %".732" = getelementptr inbounds double, double* %"V", i64 6
  store double %"V_0_3", double* %".732"
  %".734" = getelementptr inbounds double, double* %"V", i64 7
  store double              0x0, double* %".734"
  %".736" = getelementptr inbounds double, double* %"V", i64 8
  store double %"V_2_3", double* %".736"
  %".738" = getelementptr inbounds double, double* %"OM", i64 6
  store double              0x0, double* %".738"
  %".740" = getelementptr inbounds double, double* %"OM", i64 7
  store double %"qd_FB_R2", double* %".740"
  %".742" = getelementptr inbounds double, double* %"OM", i64 8
  store double              0x0, double* %".742"
  %".744" = getelementptr inbounds double, double* %"R", i64 18
  store double %"C_FB_R2", double* %".744"
  %".746" = getelementptr inbounds double, double* %"R", i64 19
  store double              0x0, double* %".746"
  %".748" = getelementptr inbounds double, double* %"R", i64 20
  store double %"S_FB_R2", double* %".748"
  %".750" = getelementptr inbounds double, double* %"R", i64 21
  store double              0x0, double* %".750"
  %".752" = getelementptr inbounds double, double* %"R", i64 22
  store double 0x3ff0000000000000, double* %".752"
  %".754" = getelementptr inbounds double, double* %"R", i64 23
  store double              0x0, double* %".754"
  %".756" = getelementptr inbounds double, double* %"R", i64 24
  store double %".609", double* %".756"
  %".758" = getelementptr inbounds double, double* %"R", i64 25
  store double              0x0, double* %".758"
  %".760" = getelementptr inbounds double, double* %"R", i64 26
  store double %"C_FB_R2", double* %".760"
  %".762" = getelementptr inbounds double, double* %"JdQd", i64 12
  store double %"JdQd_0_2", double* %".762"
  %".764" = getelementptr inbounds double, double* %"JdQd", i64 13
  store double              0x0, double* %".764"
  %".766" = getelementptr inbounds double, double* %"JdQd", i64 14
  store double %"JdQd_2_2", double* %".766"
  %".768" = getelementptr inbounds double, double* %"JdQd", i64 15
  store double              0x0, double* %".768"
  %".770" = getelementptr inbounds double, double* %"JdQd", i64 16
  store double              0x0, double* %".770"
  %".772" = getelementptr inbounds double, double* %"JdQd", i64 17
  store double              0x0, double* %".772"
  %".774" = getelementptr inbounds double, double* %"J", i64 108
  store double 0x3ff0000000000000, double* %".774"
  %".776" = getelementptr inbounds double, double* %"J", i64 127
  store double 0x3ff0000000000000, double* %".776"
  %".778" = getelementptr inbounds double, double* %"J", i64 110
  store double %"J_2_0_2", double* %".778"
  %".780" = getelementptr inbounds double, double* %"J", i64 128
  store double %"J_2_2_2", double* %".780"
  %".782" = getelementptr inbounds double, double* %"J", i64 146
  store double 0x3ff0000000000000, double* %".782"
  %".784" = getelementptr inbounds double, double* %"P", i64 9
  store double %"q_FB_T1", double* %".784"
  %".786" = getelementptr inbounds double, double* %"P", i64 10
  store double %"d_r_thigh_y", double* %".786"
  %".788" = getelementptr inbounds double, double* %"P", i64 11
  store double %"q_FB_T3", double* %".788"
  %".790" = getelementptr inbounds double, double* %"V", i64 9
  store double %"V_0_4", double* %".790"
  %".792" = getelementptr inbounds double, double* %"V", i64 10
  store double              0x0, double* %".792"
  %".794" = getelementptr inbounds double, double* %"V", i64 11
  store double %"V_2_4", double* %".794"
  %".796" = getelementptr inbounds double, double* %"OM", i64 9
  store double              0x0, double* %".796"
  %".798" = getelementptr inbounds double, double* %"OM", i64 10
  store double %"OM_RHipSag_y", double* %".798"
  %".800" = getelementptr inbounds double, double* %"OM", i64 11
  store double              0x0, double* %".800"
  %".802" = getelementptr inbounds double, double* %"R", i64 27
  store double %"W_RHipSag_00", double* %".802"
  %".804" = getelementptr inbounds double, double* %"R", i64 28
  store double              0x0, double* %".804"
  %".806" = getelementptr inbounds double, double* %"R", i64 29
  store double %"W_RHipSag_02", double* %".806"
  %".808" = getelementptr inbounds double, double* %"R", i64 30
  store double              0x0, double* %".808"
  %".810" = getelementptr inbounds double, double* %"R", i64 31
  store double 0x3ff0000000000000, double* %".810"
  %".812" = getelementptr inbounds double, double* %"R", i64 32
  store double              0x0, double* %".812"
  %".814" = getelementptr inbounds double, double* %"R", i64 33
  store double %"W_RHipSag_20", double* %".814"
  %".816" = getelementptr inbounds double, double* %"R", i64 34
  store double              0x0, double* %".816"
  %".818" = getelementptr inbounds double, double* %"R", i64 35
  store double %"W_RHipSag_22", double* %".818"
  %".820" = getelementptr inbounds double, double* %"JdQd", i64 18
  store double              0x0, double* %".820"
  %".822" = getelementptr inbounds double, double* %"JdQd", i64 19
  store double              0x0, double* %".822"
  %".824" = getelementptr inbounds double, double* %"JdQd", i64 20
  store double              0x0, double* %".824"
  %".826" = getelementptr inbounds double, double* %"JdQd", i64 21
  store double              0x0, double* %".826"
  %".828" = getelementptr inbounds double, double* %"JdQd", i64 22
  store double              0x0, double* %".828"
  %".830" = getelementptr inbounds double, double* %"JdQd", i64 23
  store double              0x0, double* %".830"
  %".832" = getelementptr inbounds double, double* %"J", i64 162
  store double 0x3ff0000000000000, double* %".832"
  %".834" = getelementptr inbounds double, double* %"J", i64 181
  store double 0x3ff0000000000000, double* %".834"
  %".836" = getelementptr inbounds double, double* %"J", i64 200
  store double 0x3ff0000000000000, double* %".836"
  %".838" = getelementptr inbounds double, double* %"J", i64 201
  store double 0x3ff0000000000000, double* %".838"
  %".840" = getelementptr inbounds double, double* %"P", i64 12
  store double %"P_RKneeSag_x", double* %".840"
  %".842" = getelementptr inbounds double, double* %"P", i64 13
  store double %"d_r_thigh_y", double* %".842"
  %".844" = getelementptr inbounds double, double* %"P", i64 14
  store double %"P_RKneeSag_z", double* %".844"
  %".846" = getelementptr inbounds double, double* %"V", i64 12
  store double %"V_0_5", double* %".846"
  %".848" = getelementptr inbounds double, double* %"V", i64 13
  store double              0x0, double* %".848"
  %".850" = getelementptr inbounds double, double* %"V", i64 14
  store double %"V_2_5", double* %".850"
  %".852" = getelementptr inbounds double, double* %"OM", i64 12
  store double              0x0, double* %".852"
  %".854" = getelementptr inbounds double, double* %"OM", i64 13
  store double %"OM_RKneeSag_y", double* %".854"
  %".856" = getelementptr inbounds double, double* %"OM", i64 14
  store double              0x0, double* %".856"
  %".858" = getelementptr inbounds double, double* %"R", i64 36
  store double %"W_RKneeSag_00", double* %".858"
  %".860" = getelementptr inbounds double, double* %"R", i64 37
  store double              0x0, double* %".860"
  %".862" = getelementptr inbounds double, double* %"R", i64 38
  store double %"W_RKneeSag_02", double* %".862"
  %".864" = getelementptr inbounds double, double* %"R", i64 39
  store double              0x0, double* %".864"
  %".866" = getelementptr inbounds double, double* %"R", i64 40
  store double 0x3ff0000000000000, double* %".866"
  %".868" = getelementptr inbounds double, double* %"R", i64 41
  store double              0x0, double* %".868"
  %".870" = getelementptr inbounds double, double* %"R", i64 42
  store double %"W_RKneeSag_20", double* %".870"
  %".872" = getelementptr inbounds double, double* %"R", i64 43
  store double              0x0, double* %".872"
  %".874" = getelementptr inbounds double, double* %"R", i64 44
  store double %"W_RKneeSag_22", double* %".874"
  %".876" = getelementptr inbounds double, double* %"JdQd", i64 24
  store double %"JdQd_0_3", double* %".876"
  %".878" = getelementptr inbounds double, double* %"JdQd", i64 25
  store double              0x0, double* %".878"
  %".880" = getelementptr inbounds double, double* %"JdQd", i64 26
  store double %"JdQd_2_3", double* %".880"
  %".882" = getelementptr inbounds double, double* %"JdQd", i64 27
  store double              0x0, double* %".882"
  %".884" = getelementptr inbounds double, double* %"JdQd", i64 28
  store double              0x0, double* %".884"
  %".886" = getelementptr inbounds double, double* %"JdQd", i64 29
  store double              0x0, double* %".886"
  %".888" = getelementptr inbounds double, double* %"J", i64 216
  store double 0x3ff0000000000000, double* %".888"
  %".890" = getelementptr inbounds double, double* %"J", i64 235
  store double 0x3ff0000000000000, double* %".890"
  %".892" = getelementptr inbounds double, double* %"J", i64 218
  store double %"J_4_0_2", double* %".892"
  %".894" = getelementptr inbounds double, double* %"J", i64 236
  store double %"J_4_2_2", double* %".894"
  %".896" = getelementptr inbounds double, double* %"J", i64 254
  store double 0x3ff0000000000000, double* %".896"
  %".898" = getelementptr inbounds double, double* %"J", i64 219
  store double %"J_4_0_3", double* %".898"
  %".900" = getelementptr inbounds double, double* %"J", i64 237
  store double %"J_4_2_3", double* %".900"
  %".902" = getelementptr inbounds double, double* %"J", i64 255
  store double 0x3ff0000000000000, double* %".902"
  %".904" = getelementptr inbounds double, double* %"J", i64 256
  store double 0x3ff0000000000000, double* %".904"
  %".906" = getelementptr inbounds double, double* %"P", i64 15
  store double %"P_RAnkSag_x", double* %".906"
  %".908" = getelementptr inbounds double, double* %"P", i64 16
  store double %"d_r_thigh_y", double* %".908"
  %".910" = getelementptr inbounds double, double* %"P", i64 17
  store double %"P_RAnkSag_z", double* %".910"
  %".912" = getelementptr inbounds double, double* %"V", i64 15
  store double %"V_0_6", double* %".912"
  %".914" = getelementptr inbounds double, double* %"V", i64 16
  store double              0x0, double* %".914"
  %".916" = getelementptr inbounds double, double* %"V", i64 17
  store double %"V_2_6", double* %".916"
  %".918" = getelementptr inbounds double, double* %"OM", i64 15
  store double              0x0, double* %".918"
  %".920" = getelementptr inbounds double, double* %"OM", i64 16
  store double %"OM_RAnkSag_y", double* %".920"
  %".922" = getelementptr inbounds double, double* %"OM", i64 17
  store double              0x0, double* %".922"
  %".924" = getelementptr inbounds double, double* %"R", i64 45
  store double %"W_RAnkSag_00", double* %".924"
  %".926" = getelementptr inbounds double, double* %"R", i64 46
  store double              0x0, double* %".926"
  %".928" = getelementptr inbounds double, double* %"R", i64 47
  store double %"W_RAnkSag_02", double* %".928"
  %".930" = getelementptr inbounds double, double* %"R", i64 48
  store double              0x0, double* %".930"
  %".932" = getelementptr inbounds double, double* %"R", i64 49
  store double 0x3ff0000000000000, double* %".932"
  %".934" = getelementptr inbounds double, double* %"R", i64 50
  store double              0x0, double* %".934"
  %".936" = getelementptr inbounds double, double* %"R", i64 51
  store double %"W_RAnkSag_20", double* %".936"
  %".938" = getelementptr inbounds double, double* %"R", i64 52
  store double              0x0, double* %".938"
  %".940" = getelementptr inbounds double, double* %"R", i64 53
  store double %"W_RAnkSag_22", double* %".940"
  %".942" = getelementptr inbounds double, double* %"JdQd", i64 30
  store double %"JdQd_0_4", double* %".942"
  %".944" = getelementptr inbounds double, double* %"JdQd", i64 31
  store double              0x0, double* %".944"
  %".946" = getelementptr inbounds double, double* %"JdQd", i64 32
  store double %"JdQd_2_4", double* %".946"
  %".948" = getelementptr inbounds double, double* %"JdQd", i64 33
  store double              0x0, double* %".948"
  %".950" = getelementptr inbounds double, double* %"JdQd", i64 34
  store double              0x0, double* %".950"
  %".952" = getelementptr inbounds double, double* %"JdQd", i64 35
  store double              0x0, double* %".952"
  %".954" = getelementptr inbounds double, double* %"J", i64 270
  store double 0x3ff0000000000000, double* %".954"
  %".956" = getelementptr inbounds double, double* %"J", i64 289
  store double 0x3ff0000000000000, double* %".956"
  %".958" = getelementptr inbounds double, double* %"J", i64 272
  store double %"J_5_0_2", double* %".958"
  %".960" = getelementptr inbounds double, double* %"J", i64 290
  store double %"J_5_2_2", double* %".960"
  %".962" = getelementptr inbounds double, double* %"J", i64 308
  store double 0x3ff0000000000000, double* %".962"
  %".964" = getelementptr inbounds double, double* %"J", i64 273
  store double %"J_5_0_3", double* %".964"
  %".966" = getelementptr inbounds double, double* %"J", i64 291
  store double %"J_5_2_3", double* %".966"
  %".968" = getelementptr inbounds double, double* %"J", i64 309
  store double 0x3ff0000000000000, double* %".968"
  %".970" = getelementptr inbounds double, double* %"J", i64 274
  store double %"J_5_0_4", double* %".970"
  %".972" = getelementptr inbounds double, double* %"J", i64 292
  store double %"J_5_2_4", double* %".972"
  %".974" = getelementptr inbounds double, double* %"J", i64 310
  store double 0x3ff0000000000000, double* %".974"
  %".976" = getelementptr inbounds double, double* %"J", i64 311
  store double 0x3ff0000000000000, double* %".976"
  %".978" = getelementptr inbounds double, double* %"P", i64 18
  store double %"PT_r_heel_x", double* %".978"
  %".980" = getelementptr inbounds double, double* %"P", i64 19
  store double %"d_r_thigh_y", double* %".980"
  %".982" = getelementptr inbounds double, double* %"P", i64 20
  store double %"PT_r_heel_z", double* %".982"
  %".984" = getelementptr inbounds double, double* %"V", i64 18
  store double %"V_0_7", double* %".984"
  %".986" = getelementptr inbounds double, double* %"V", i64 19
  store double              0x0, double* %".986"
  %".988" = getelementptr inbounds double, double* %"V", i64 20
  store double %"V_2_7", double* %".988"
  %".990" = getelementptr inbounds double, double* %"OM", i64 18
  store double              0x0, double* %".990"
  %".992" = getelementptr inbounds double, double* %"OM", i64 19
  store double %"OM_RAnkSag_y", double* %".992"
  %".994" = getelementptr inbounds double, double* %"OM", i64 20
  store double              0x0, double* %".994"
  %".996" = getelementptr inbounds double, double* %"R", i64 54
  store double %"W_RAnkSag_00", double* %".996"
  %".998" = getelementptr inbounds double, double* %"R", i64 55
  store double              0x0, double* %".998"
  %".1000" = getelementptr inbounds double, double* %"R", i64 56
  store double %"W_RAnkSag_02", double* %".1000"
  %".1002" = getelementptr inbounds double, double* %"R", i64 57
  store double              0x0, double* %".1002"
  %".1004" = getelementptr inbounds double, double* %"R", i64 58
  store double 0x3ff0000000000000, double* %".1004"
  %".1006" = getelementptr inbounds double, double* %"R", i64 59
  store double              0x0, double* %".1006"
  %".1008" = getelementptr inbounds double, double* %"R", i64 60
  store double %"W_RAnkSag_20", double* %".1008"
  %".1010" = getelementptr inbounds double, double* %"R", i64 61
  store double              0x0, double* %".1010"
  %".1012" = getelementptr inbounds double, double* %"R", i64 62
  store double %"W_RAnkSag_22", double* %".1012"
  %".1014" = getelementptr inbounds double, double* %"JdQd", i64 36
  store double %"JdQd_0_5", double* %".1014"
  %".1016" = getelementptr inbounds double, double* %"JdQd", i64 37
  store double              0x0, double* %".1016"
  %".1018" = getelementptr inbounds double, double* %"JdQd", i64 38
  store double %"JdQd_2_5", double* %".1018"
  %".1020" = getelementptr inbounds double, double* %"JdQd", i64 39
  store double              0x0, double* %".1020"
  %".1022" = getelementptr inbounds double, double* %"JdQd", i64 40
  store double              0x0, double* %".1022"
  %".1024" = getelementptr inbounds double, double* %"JdQd", i64 41
  store double              0x0, double* %".1024"
  %".1026" = getelementptr inbounds double, double* %"J", i64 324
  store double 0x3ff0000000000000, double* %".1026"
  %".1028" = getelementptr inbounds double, double* %"J", i64 343
  store double 0x3ff0000000000000, double* %".1028"
  %".1030" = getelementptr inbounds double, double* %"J", i64 326
  store double %"J_6_0_2", double* %".1030"
  %".1032" = getelementptr inbounds double, double* %"J", i64 344
  store double %"J_6_2_2", double* %".1032"
  %".1034" = getelementptr inbounds double, double* %"J", i64 362
  store double 0x3ff0000000000000, double* %".1034"
  %".1036" = getelementptr inbounds double, double* %"J", i64 327
  store double %"J_6_0_3", double* %".1036"
  %".1038" = getelementptr inbounds double, double* %"J", i64 345
  store double %"J_6_2_3", double* %".1038"
  %".1040" = getelementptr inbounds double, double* %"J", i64 363
  store double 0x3ff0000000000000, double* %".1040"
  %".1042" = getelementptr inbounds double, double* %"J", i64 328
  store double %"J_6_0_4", double* %".1042"
  %".1044" = getelementptr inbounds double, double* %"J", i64 346
  store double %"J_6_2_4", double* %".1044"
  %".1046" = getelementptr inbounds double, double* %"J", i64 364
  store double 0x3ff0000000000000, double* %".1046"
  %".1048" = getelementptr inbounds double, double* %"J", i64 329
  store double %"J_6_0_5", double* %".1048"
  %".1050" = getelementptr inbounds double, double* %"J", i64 347
  store double %"J_6_2_5", double* %".1050"
  %".1052" = getelementptr inbounds double, double* %"J", i64 365
  store double 0x3ff0000000000000, double* %".1052"
  %".1054" = getelementptr inbounds double, double* %"P", i64 21
  store double %"PT_r_ball_x", double* %".1054"
  %".1056" = getelementptr inbounds double, double* %"P", i64 22
  store double %"d_r_thigh_y", double* %".1056"
  %".1058" = getelementptr inbounds double, double* %"P", i64 23
  store double %"PT_r_ball_z", double* %".1058"
  %".1060" = getelementptr inbounds double, double* %"V", i64 21
  store double %"V_0_8", double* %".1060"
  %".1062" = getelementptr inbounds double, double* %"V", i64 22
  store double              0x0, double* %".1062"
  %".1064" = getelementptr inbounds double, double* %"V", i64 23
  store double %"V_2_8", double* %".1064"
  %".1066" = getelementptr inbounds double, double* %"OM", i64 21
  store double              0x0, double* %".1066"
  %".1068" = getelementptr inbounds double, double* %"OM", i64 22
  store double %"OM_RAnkSag_y", double* %".1068"
  %".1070" = getelementptr inbounds double, double* %"OM", i64 23
  store double              0x0, double* %".1070"
  %".1072" = getelementptr inbounds double, double* %"R", i64 63
  store double %"W_RAnkSag_00", double* %".1072"
  %".1074" = getelementptr inbounds double, double* %"R", i64 64
  store double              0x0, double* %".1074"
  %".1076" = getelementptr inbounds double, double* %"R", i64 65
  store double %"W_RAnkSag_02", double* %".1076"
  %".1078" = getelementptr inbounds double, double* %"R", i64 66
  store double              0x0, double* %".1078"
  %".1080" = getelementptr inbounds double, double* %"R", i64 67
  store double 0x3ff0000000000000, double* %".1080"
  %".1082" = getelementptr inbounds double, double* %"R", i64 68
  store double              0x0, double* %".1082"
  %".1084" = getelementptr inbounds double, double* %"R", i64 69
  store double %"W_RAnkSag_20", double* %".1084"
  %".1086" = getelementptr inbounds double, double* %"R", i64 70
  store double              0x0, double* %".1086"
  %".1088" = getelementptr inbounds double, double* %"R", i64 71
  store double %"W_RAnkSag_22", double* %".1088"
  %".1090" = getelementptr inbounds double, double* %"JdQd", i64 42
  store double %"JdQd_0_6", double* %".1090"
  %".1092" = getelementptr inbounds double, double* %"JdQd", i64 43
  store double              0x0, double* %".1092"
  %".1094" = getelementptr inbounds double, double* %"JdQd", i64 44
  store double %"JdQd_2_6", double* %".1094"
  %".1096" = getelementptr inbounds double, double* %"JdQd", i64 45
  store double              0x0, double* %".1096"
  %".1098" = getelementptr inbounds double, double* %"JdQd", i64 46
  store double              0x0, double* %".1098"
  %".1100" = getelementptr inbounds double, double* %"JdQd", i64 47
  store double              0x0, double* %".1100"
  %".1102" = getelementptr inbounds double, double* %"J", i64 378
  store double 0x3ff0000000000000, double* %".1102"
  %".1104" = getelementptr inbounds double, double* %"J", i64 397
  store double 0x3ff0000000000000, double* %".1104"
  %".1106" = getelementptr inbounds double, double* %"J", i64 380
  store double %"J_7_0_2", double* %".1106"
  %".1108" = getelementptr inbounds double, double* %"J", i64 398
  store double %"J_7_2_2", double* %".1108"
  %".1110" = getelementptr inbounds double, double* %"J", i64 416
  store double 0x3ff0000000000000, double* %".1110"
  %".1112" = getelementptr inbounds double, double* %"J", i64 381
  store double %"J_7_0_3", double* %".1112"
  %".1114" = getelementptr inbounds double, double* %"J", i64 399
  store double %"J_7_2_3", double* %".1114"
  %".1116" = getelementptr inbounds double, double* %"J", i64 417
  store double 0x3ff0000000000000, double* %".1116"
  %".1118" = getelementptr inbounds double, double* %"J", i64 382
  store double %"J_7_0_4", double* %".1118"
  %".1120" = getelementptr inbounds double, double* %"J", i64 400
  store double %"J_7_2_4", double* %".1120"
  %".1122" = getelementptr inbounds double, double* %"J", i64 418
  store double 0x3ff0000000000000, double* %".1122"
  %".1124" = getelementptr inbounds double, double* %"J", i64 383
  store double %"J_7_0_5", double* %".1124"
  %".1126" = getelementptr inbounds double, double* %"J", i64 401
  store double %"J_7_2_5", double* %".1126"
  %".1128" = getelementptr inbounds double, double* %"J", i64 419
  store double 0x3ff0000000000000, double* %".1128"
  %".1130" = getelementptr inbounds double, double* %"P", i64 24
  store double %"PT_r_sole_x", double* %".1130"
  %".1132" = getelementptr inbounds double, double* %"P", i64 25
  store double %"d_r_thigh_y", double* %".1132"
  %".1134" = getelementptr inbounds double, double* %"P", i64 26
  store double %"PT_r_sole_z", double* %".1134"
  %".1136" = getelementptr inbounds double, double* %"V", i64 24
  store double %"V_0_9", double* %".1136"
  %".1138" = getelementptr inbounds double, double* %"V", i64 25
  store double              0x0, double* %".1138"
  %".1140" = getelementptr inbounds double, double* %"V", i64 26
  store double %"V_2_9", double* %".1140"
  %".1142" = getelementptr inbounds double, double* %"OM", i64 24
  store double              0x0, double* %".1142"
  %".1144" = getelementptr inbounds double, double* %"OM", i64 25
  store double %"OM_RAnkSag_y", double* %".1144"
  %".1146" = getelementptr inbounds double, double* %"OM", i64 26
  store double              0x0, double* %".1146"
  %".1148" = getelementptr inbounds double, double* %"R", i64 72
  store double %"W_RAnkSag_00", double* %".1148"
  %".1150" = getelementptr inbounds double, double* %"R", i64 73
  store double              0x0, double* %".1150"
  %".1152" = getelementptr inbounds double, double* %"R", i64 74
  store double %"W_RAnkSag_02", double* %".1152"
  %".1154" = getelementptr inbounds double, double* %"R", i64 75
  store double              0x0, double* %".1154"
  %".1156" = getelementptr inbounds double, double* %"R", i64 76
  store double 0x3ff0000000000000, double* %".1156"
  %".1158" = getelementptr inbounds double, double* %"R", i64 77
  store double              0x0, double* %".1158"
  %".1160" = getelementptr inbounds double, double* %"R", i64 78
  store double %"W_RAnkSag_20", double* %".1160"
  %".1162" = getelementptr inbounds double, double* %"R", i64 79
  store double              0x0, double* %".1162"
  %".1164" = getelementptr inbounds double, double* %"R", i64 80
  store double %"W_RAnkSag_22", double* %".1164"
  %".1166" = getelementptr inbounds double, double* %"JdQd", i64 48
  store double %"JdQd_0_7", double* %".1166"
  %".1168" = getelementptr inbounds double, double* %"JdQd", i64 49
  store double              0x0, double* %".1168"
  %".1170" = getelementptr inbounds double, double* %"JdQd", i64 50
  store double %"JdQd_2_7", double* %".1170"
  %".1172" = getelementptr inbounds double, double* %"JdQd", i64 51
  store double              0x0, double* %".1172"
  %".1174" = getelementptr inbounds double, double* %"JdQd", i64 52
  store double              0x0, double* %".1174"
  %".1176" = getelementptr inbounds double, double* %"JdQd", i64 53
  store double              0x0, double* %".1176"
  %".1178" = getelementptr inbounds double, double* %"J", i64 432
  store double 0x3ff0000000000000, double* %".1178"
  %".1180" = getelementptr inbounds double, double* %"J", i64 451
  store double 0x3ff0000000000000, double* %".1180"
  %".1182" = getelementptr inbounds double, double* %"J", i64 434
  store double %"J_8_0_2", double* %".1182"
  %".1184" = getelementptr inbounds double, double* %"J", i64 452
  store double %"J_8_2_2", double* %".1184"
  %".1186" = getelementptr inbounds double, double* %"J", i64 470
  store double 0x3ff0000000000000, double* %".1186"
  %".1188" = getelementptr inbounds double, double* %"J", i64 435
  store double %"J_8_0_3", double* %".1188"
  %".1190" = getelementptr inbounds double, double* %"J", i64 453
  store double %"J_8_2_3", double* %".1190"
  %".1192" = getelementptr inbounds double, double* %"J", i64 471
  store double 0x3ff0000000000000, double* %".1192"
  %".1194" = getelementptr inbounds double, double* %"J", i64 436
  store double %"J_8_0_4", double* %".1194"
  %".1196" = getelementptr inbounds double, double* %"J", i64 454
  store double %"J_8_2_4", double* %".1196"
  %".1198" = getelementptr inbounds double, double* %"J", i64 472
  store double 0x3ff0000000000000, double* %".1198"
  %".1200" = getelementptr inbounds double, double* %"J", i64 437
  store double %"J_8_0_5", double* %".1200"
  %".1202" = getelementptr inbounds double, double* %"J", i64 455
  store double %"J_8_2_5", double* %".1202"
  %".1204" = getelementptr inbounds double, double* %"J", i64 473
  store double 0x3ff0000000000000, double* %".1204"
  %".1206" = getelementptr inbounds double, double* %"P", i64 27
  store double %"q_FB_T1", double* %".1206"
  %".1208" = getelementptr inbounds double, double* %"P", i64 28
  store double %"d_l_thigh_y", double* %".1208"
  %".1210" = getelementptr inbounds double, double* %"P", i64 29
  store double %"q_FB_T3", double* %".1210"
  %".1212" = getelementptr inbounds double, double* %"V", i64 27
  store double %"V_0_10", double* %".1212"
  %".1214" = getelementptr inbounds double, double* %"V", i64 28
  store double              0x0, double* %".1214"
  %".1216" = getelementptr inbounds double, double* %"V", i64 29
  store double %"V_2_10", double* %".1216"
  %".1218" = getelementptr inbounds double, double* %"OM", i64 27
  store double              0x0, double* %".1218"
  %".1220" = getelementptr inbounds double, double* %"OM", i64 28
  store double %"OM_LHipSag_y", double* %".1220"
  %".1222" = getelementptr inbounds double, double* %"OM", i64 29
  store double              0x0, double* %".1222"
  %".1224" = getelementptr inbounds double, double* %"R", i64 81
  store double %"W_LHipSag_00", double* %".1224"
  %".1226" = getelementptr inbounds double, double* %"R", i64 82
  store double              0x0, double* %".1226"
  %".1228" = getelementptr inbounds double, double* %"R", i64 83
  store double %"W_LHipSag_02", double* %".1228"
  %".1230" = getelementptr inbounds double, double* %"R", i64 84
  store double              0x0, double* %".1230"
  %".1232" = getelementptr inbounds double, double* %"R", i64 85
  store double 0x3ff0000000000000, double* %".1232"
  %".1234" = getelementptr inbounds double, double* %"R", i64 86
  store double              0x0, double* %".1234"
  %".1236" = getelementptr inbounds double, double* %"R", i64 87
  store double %"W_LHipSag_20", double* %".1236"
  %".1238" = getelementptr inbounds double, double* %"R", i64 88
  store double              0x0, double* %".1238"
  %".1240" = getelementptr inbounds double, double* %"R", i64 89
  store double %"W_LHipSag_22", double* %".1240"
  %".1242" = getelementptr inbounds double, double* %"JdQd", i64 54
  store double              0x0, double* %".1242"
  %".1244" = getelementptr inbounds double, double* %"JdQd", i64 55
  store double              0x0, double* %".1244"
  %".1246" = getelementptr inbounds double, double* %"JdQd", i64 56
  store double              0x0, double* %".1246"
  %".1248" = getelementptr inbounds double, double* %"JdQd", i64 57
  store double              0x0, double* %".1248"
  %".1250" = getelementptr inbounds double, double* %"JdQd", i64 58
  store double              0x0, double* %".1250"
  %".1252" = getelementptr inbounds double, double* %"JdQd", i64 59
  store double              0x0, double* %".1252"
  %".1254" = getelementptr inbounds double, double* %"J", i64 486
  store double 0x3ff0000000000000, double* %".1254"
  %".1256" = getelementptr inbounds double, double* %"J", i64 505
  store double 0x3ff0000000000000, double* %".1256"
  %".1258" = getelementptr inbounds double, double* %"J", i64 524
  store double 0x3ff0000000000000, double* %".1258"
  %".1260" = getelementptr inbounds double, double* %"J", i64 528
  store double 0x3ff0000000000000, double* %".1260"
  %".1262" = getelementptr inbounds double, double* %"P", i64 30
  store double %"P_LKneeSag_x", double* %".1262"
  %".1264" = getelementptr inbounds double, double* %"P", i64 31
  store double %"d_l_thigh_y", double* %".1264"
  %".1266" = getelementptr inbounds double, double* %"P", i64 32
  store double %"P_LKneeSag_z", double* %".1266"
  %".1268" = getelementptr inbounds double, double* %"V", i64 30
  store double %"V_0_11", double* %".1268"
  %".1270" = getelementptr inbounds double, double* %"V", i64 31
  store double              0x0, double* %".1270"
  %".1272" = getelementptr inbounds double, double* %"V", i64 32
  store double %"V_2_11", double* %".1272"
  %".1274" = getelementptr inbounds double, double* %"OM", i64 30
  store double              0x0, double* %".1274"
  %".1276" = getelementptr inbounds double, double* %"OM", i64 31
  store double %"OM_LKneeSag_y", double* %".1276"
  %".1278" = getelementptr inbounds double, double* %"OM", i64 32
  store double              0x0, double* %".1278"
  %".1280" = getelementptr inbounds double, double* %"R", i64 90
  store double %"W_LKneeSag_00", double* %".1280"
  %".1282" = getelementptr inbounds double, double* %"R", i64 91
  store double              0x0, double* %".1282"
  %".1284" = getelementptr inbounds double, double* %"R", i64 92
  store double %"W_LKneeSag_02", double* %".1284"
  %".1286" = getelementptr inbounds double, double* %"R", i64 93
  store double              0x0, double* %".1286"
  %".1288" = getelementptr inbounds double, double* %"R", i64 94
  store double 0x3ff0000000000000, double* %".1288"
  %".1290" = getelementptr inbounds double, double* %"R", i64 95
  store double              0x0, double* %".1290"
  %".1292" = getelementptr inbounds double, double* %"R", i64 96
  store double %"W_LKneeSag_20", double* %".1292"
  %".1294" = getelementptr inbounds double, double* %"R", i64 97
  store double              0x0, double* %".1294"
  %".1296" = getelementptr inbounds double, double* %"R", i64 98
  store double %"W_LKneeSag_22", double* %".1296"
  %".1298" = getelementptr inbounds double, double* %"JdQd", i64 60
  store double %"JdQd_0_8", double* %".1298"
  %".1300" = getelementptr inbounds double, double* %"JdQd", i64 61
  store double              0x0, double* %".1300"
  %".1302" = getelementptr inbounds double, double* %"JdQd", i64 62
  store double %"JdQd_2_8", double* %".1302"
  %".1304" = getelementptr inbounds double, double* %"JdQd", i64 63
  store double              0x0, double* %".1304"
  %".1306" = getelementptr inbounds double, double* %"JdQd", i64 64
  store double              0x0, double* %".1306"
  %".1308" = getelementptr inbounds double, double* %"JdQd", i64 65
  store double              0x0, double* %".1308"
  %".1310" = getelementptr inbounds double, double* %"J", i64 540
  store double 0x3ff0000000000000, double* %".1310"
  %".1312" = getelementptr inbounds double, double* %"J", i64 559
  store double 0x3ff0000000000000, double* %".1312"
  %".1314" = getelementptr inbounds double, double* %"J", i64 542
  store double %"J_10_0_2", double* %".1314"
  %".1316" = getelementptr inbounds double, double* %"J", i64 560
  store double %"J_10_2_2", double* %".1316"
  %".1318" = getelementptr inbounds double, double* %"J", i64 578
  store double 0x3ff0000000000000, double* %".1318"
  %".1320" = getelementptr inbounds double, double* %"J", i64 546
  store double %"J_10_0_6", double* %".1320"
  %".1322" = getelementptr inbounds double, double* %"J", i64 564
  store double %"J_10_2_6", double* %".1322"
  %".1324" = getelementptr inbounds double, double* %"J", i64 582
  store double 0x3ff0000000000000, double* %".1324"
  %".1326" = getelementptr inbounds double, double* %"J", i64 583
  store double 0x3ff0000000000000, double* %".1326"
  %".1328" = getelementptr inbounds double, double* %"P", i64 33
  store double %"P_LAnkSag_x", double* %".1328"
  %".1330" = getelementptr inbounds double, double* %"P", i64 34
  store double %"d_l_thigh_y", double* %".1330"
  %".1332" = getelementptr inbounds double, double* %"P", i64 35
  store double %"P_LAnkSag_z", double* %".1332"
  %".1334" = getelementptr inbounds double, double* %"V", i64 33
  store double %"V_0_12", double* %".1334"
  %".1336" = getelementptr inbounds double, double* %"V", i64 34
  store double              0x0, double* %".1336"
  %".1338" = getelementptr inbounds double, double* %"V", i64 35
  store double %"V_2_12", double* %".1338"
  %".1340" = getelementptr inbounds double, double* %"OM", i64 33
  store double              0x0, double* %".1340"
  %".1342" = getelementptr inbounds double, double* %"OM", i64 34
  store double %"OM_LAnkSag_y", double* %".1342"
  %".1344" = getelementptr inbounds double, double* %"OM", i64 35
  store double              0x0, double* %".1344"
  %".1346" = getelementptr inbounds double, double* %"R", i64 99
  store double %"W_LAnkSag_00", double* %".1346"
  %".1348" = getelementptr inbounds double, double* %"R", i64 100
  store double              0x0, double* %".1348"
  %".1350" = getelementptr inbounds double, double* %"R", i64 101
  store double %"W_LAnkSag_02", double* %".1350"
  %".1352" = getelementptr inbounds double, double* %"R", i64 102
  store double              0x0, double* %".1352"
  %".1354" = getelementptr inbounds double, double* %"R", i64 103
  store double 0x3ff0000000000000, double* %".1354"
  %".1356" = getelementptr inbounds double, double* %"R", i64 104
  store double              0x0, double* %".1356"
  %".1358" = getelementptr inbounds double, double* %"R", i64 105
  store double %"W_LAnkSag_20", double* %".1358"
  %".1360" = getelementptr inbounds double, double* %"R", i64 106
  store double              0x0, double* %".1360"
  %".1362" = getelementptr inbounds double, double* %"R", i64 107
  store double %"W_LAnkSag_22", double* %".1362"
  %".1364" = getelementptr inbounds double, double* %"JdQd", i64 66
  store double %"JdQd_0_9", double* %".1364"
  %".1366" = getelementptr inbounds double, double* %"JdQd", i64 67
  store double              0x0, double* %".1366"
  %".1368" = getelementptr inbounds double, double* %"JdQd", i64 68
  store double %"JdQd_2_9", double* %".1368"
  %".1370" = getelementptr inbounds double, double* %"JdQd", i64 69
  store double              0x0, double* %".1370"
  %".1372" = getelementptr inbounds double, double* %"JdQd", i64 70
  store double              0x0, double* %".1372"
  %".1374" = getelementptr inbounds double, double* %"JdQd", i64 71
  store double              0x0, double* %".1374"
  %".1376" = getelementptr inbounds double, double* %"J", i64 594
  store double 0x3ff0000000000000, double* %".1376"
  %".1378" = getelementptr inbounds double, double* %"J", i64 613
  store double 0x3ff0000000000000, double* %".1378"
  %".1380" = getelementptr inbounds double, double* %"J", i64 596
  store double %"J_11_0_2", double* %".1380"
  %".1382" = getelementptr inbounds double, double* %"J", i64 614
  store double %"J_11_2_2", double* %".1382"
  %".1384" = getelementptr inbounds double, double* %"J", i64 632
  store double 0x3ff0000000000000, double* %".1384"
  %".1386" = getelementptr inbounds double, double* %"J", i64 600
  store double %"J_11_0_6", double* %".1386"
  %".1388" = getelementptr inbounds double, double* %"J", i64 618
  store double %"J_11_2_6", double* %".1388"
  %".1390" = getelementptr inbounds double, double* %"J", i64 636
  store double 0x3ff0000000000000, double* %".1390"
  %".1392" = getelementptr inbounds double, double* %"J", i64 601
  store double %"J_11_0_7", double* %".1392"
  %".1394" = getelementptr inbounds double, double* %"J", i64 619
  store double %"J_11_2_7", double* %".1394"
  %".1396" = getelementptr inbounds double, double* %"J", i64 637
  store double 0x3ff0000000000000, double* %".1396"
  %".1398" = getelementptr inbounds double, double* %"J", i64 638
  store double 0x3ff0000000000000, double* %".1398"
  %".1400" = getelementptr inbounds double, double* %"P", i64 36
  store double %"PT_l_heel_x", double* %".1400"
  %".1402" = getelementptr inbounds double, double* %"P", i64 37
  store double %"d_l_thigh_y", double* %".1402"
  %".1404" = getelementptr inbounds double, double* %"P", i64 38
  store double %"PT_l_heel_z", double* %".1404"
  %".1406" = getelementptr inbounds double, double* %"V", i64 36
  store double %"V_0_13", double* %".1406"
  %".1408" = getelementptr inbounds double, double* %"V", i64 37
  store double              0x0, double* %".1408"
  %".1410" = getelementptr inbounds double, double* %"V", i64 38
  store double %"V_2_13", double* %".1410"
  %".1412" = getelementptr inbounds double, double* %"OM", i64 36
  store double              0x0, double* %".1412"
  %".1414" = getelementptr inbounds double, double* %"OM", i64 37
  store double %"OM_LAnkSag_y", double* %".1414"
  %".1416" = getelementptr inbounds double, double* %"OM", i64 38
  store double              0x0, double* %".1416"
  %".1418" = getelementptr inbounds double, double* %"R", i64 108
  store double %"W_LAnkSag_00", double* %".1418"
  %".1420" = getelementptr inbounds double, double* %"R", i64 109
  store double              0x0, double* %".1420"
  %".1422" = getelementptr inbounds double, double* %"R", i64 110
  store double %"W_LAnkSag_02", double* %".1422"
  %".1424" = getelementptr inbounds double, double* %"R", i64 111
  store double              0x0, double* %".1424"
  %".1426" = getelementptr inbounds double, double* %"R", i64 112
  store double 0x3ff0000000000000, double* %".1426"
  %".1428" = getelementptr inbounds double, double* %"R", i64 113
  store double              0x0, double* %".1428"
  %".1430" = getelementptr inbounds double, double* %"R", i64 114
  store double %"W_LAnkSag_20", double* %".1430"
  %".1432" = getelementptr inbounds double, double* %"R", i64 115
  store double              0x0, double* %".1432"
  %".1434" = getelementptr inbounds double, double* %"R", i64 116
  store double %"W_LAnkSag_22", double* %".1434"
  %".1436" = getelementptr inbounds double, double* %"JdQd", i64 72
  store double %"JdQd_0_10", double* %".1436"
  %".1438" = getelementptr inbounds double, double* %"JdQd", i64 73
  store double              0x0, double* %".1438"
  %".1440" = getelementptr inbounds double, double* %"JdQd", i64 74
  store double %"JdQd_2_10", double* %".1440"
  %".1442" = getelementptr inbounds double, double* %"JdQd", i64 75
  store double              0x0, double* %".1442"
  %".1444" = getelementptr inbounds double, double* %"JdQd", i64 76
  store double              0x0, double* %".1444"
  %".1446" = getelementptr inbounds double, double* %"JdQd", i64 77
  store double              0x0, double* %".1446"
  %".1448" = getelementptr inbounds double, double* %"J", i64 648
  store double 0x3ff0000000000000, double* %".1448"
  %".1450" = getelementptr inbounds double, double* %"J", i64 667
  store double 0x3ff0000000000000, double* %".1450"
  %".1452" = getelementptr inbounds double, double* %"J", i64 650
  store double %"J_12_0_2", double* %".1452"
  %".1454" = getelementptr inbounds double, double* %"J", i64 668
  store double %"J_12_2_2", double* %".1454"
  %".1456" = getelementptr inbounds double, double* %"J", i64 686
  store double 0x3ff0000000000000, double* %".1456"
  %".1458" = getelementptr inbounds double, double* %"J", i64 654
  store double %"J_12_0_6", double* %".1458"
  %".1460" = getelementptr inbounds double, double* %"J", i64 672
  store double %"J_12_2_6", double* %".1460"
  %".1462" = getelementptr inbounds double, double* %"J", i64 690
  store double 0x3ff0000000000000, double* %".1462"
  %".1464" = getelementptr inbounds double, double* %"J", i64 655
  store double %"J_12_0_7", double* %".1464"
  %".1466" = getelementptr inbounds double, double* %"J", i64 673
  store double %"J_12_2_7", double* %".1466"
  %".1468" = getelementptr inbounds double, double* %"J", i64 691
  store double 0x3ff0000000000000, double* %".1468"
  %".1470" = getelementptr inbounds double, double* %"J", i64 656
  store double %"J_12_0_8", double* %".1470"
  %".1472" = getelementptr inbounds double, double* %"J", i64 674
  store double %"J_12_2_8", double* %".1472"
  %".1474" = getelementptr inbounds double, double* %"J", i64 692
  store double 0x3ff0000000000000, double* %".1474"
  %".1476" = getelementptr inbounds double, double* %"P", i64 39
  store double %"PT_l_ball_x", double* %".1476"
  %".1478" = getelementptr inbounds double, double* %"P", i64 40
  store double %"d_l_thigh_y", double* %".1478"
  %".1480" = getelementptr inbounds double, double* %"P", i64 41
  store double %"PT_l_ball_z", double* %".1480"
  %".1482" = getelementptr inbounds double, double* %"V", i64 39
  store double %"V_0_14", double* %".1482"
  %".1484" = getelementptr inbounds double, double* %"V", i64 40
  store double              0x0, double* %".1484"
  %".1486" = getelementptr inbounds double, double* %"V", i64 41
  store double %"V_2_14", double* %".1486"
  %".1488" = getelementptr inbounds double, double* %"OM", i64 39
  store double              0x0, double* %".1488"
  %".1490" = getelementptr inbounds double, double* %"OM", i64 40
  store double %"OM_LAnkSag_y", double* %".1490"
  %".1492" = getelementptr inbounds double, double* %"OM", i64 41
  store double              0x0, double* %".1492"
  %".1494" = getelementptr inbounds double, double* %"R", i64 117
  store double %"W_LAnkSag_00", double* %".1494"
  %".1496" = getelementptr inbounds double, double* %"R", i64 118
  store double              0x0, double* %".1496"
  %".1498" = getelementptr inbounds double, double* %"R", i64 119
  store double %"W_LAnkSag_02", double* %".1498"
  %".1500" = getelementptr inbounds double, double* %"R", i64 120
  store double              0x0, double* %".1500"
  %".1502" = getelementptr inbounds double, double* %"R", i64 121
  store double 0x3ff0000000000000, double* %".1502"
  %".1504" = getelementptr inbounds double, double* %"R", i64 122
  store double              0x0, double* %".1504"
  %".1506" = getelementptr inbounds double, double* %"R", i64 123
  store double %"W_LAnkSag_20", double* %".1506"
  %".1508" = getelementptr inbounds double, double* %"R", i64 124
  store double              0x0, double* %".1508"
  %".1510" = getelementptr inbounds double, double* %"R", i64 125
  store double %"W_LAnkSag_22", double* %".1510"
  %".1512" = getelementptr inbounds double, double* %"JdQd", i64 78
  store double %"JdQd_0_11", double* %".1512"
  %".1514" = getelementptr inbounds double, double* %"JdQd", i64 79
  store double              0x0, double* %".1514"
  %".1516" = getelementptr inbounds double, double* %"JdQd", i64 80
  store double %"JdQd_2_11", double* %".1516"
  %".1518" = getelementptr inbounds double, double* %"JdQd", i64 81
  store double              0x0, double* %".1518"
  %".1520" = getelementptr inbounds double, double* %"JdQd", i64 82
  store double              0x0, double* %".1520"
  %".1522" = getelementptr inbounds double, double* %"JdQd", i64 83
  store double              0x0, double* %".1522"
  %".1524" = getelementptr inbounds double, double* %"J", i64 702
  store double 0x3ff0000000000000, double* %".1524"
  %".1526" = getelementptr inbounds double, double* %"J", i64 721
  store double 0x3ff0000000000000, double* %".1526"
  %".1528" = getelementptr inbounds double, double* %"J", i64 704
  store double %"J_13_0_2", double* %".1528"
  %".1530" = getelementptr inbounds double, double* %"J", i64 722
  store double %"J_13_2_2", double* %".1530"
  %".1532" = getelementptr inbounds double, double* %"J", i64 740
  store double 0x3ff0000000000000, double* %".1532"
  %".1534" = getelementptr inbounds double, double* %"J", i64 708
  store double %"J_13_0_6", double* %".1534"
  %".1536" = getelementptr inbounds double, double* %"J", i64 726
  store double %"J_13_2_6", double* %".1536"
  %".1538" = getelementptr inbounds double, double* %"J", i64 744
  store double 0x3ff0000000000000, double* %".1538"
  %".1540" = getelementptr inbounds double, double* %"J", i64 709
  store double %"J_13_0_7", double* %".1540"
  %".1542" = getelementptr inbounds double, double* %"J", i64 727
  store double %"J_13_2_7", double* %".1542"
  %".1544" = getelementptr inbounds double, double* %"J", i64 745
  store double 0x3ff0000000000000, double* %".1544"
  %".1546" = getelementptr inbounds double, double* %"J", i64 710
  store double %"J_13_0_8", double* %".1546"
  %".1548" = getelementptr inbounds double, double* %"J", i64 728
  store double %"J_13_2_8", double* %".1548"
  %".1550" = getelementptr inbounds double, double* %"J", i64 746
  store double 0x3ff0000000000000, double* %".1550"
  %".1552" = getelementptr inbounds double, double* %"P", i64 42
  store double %"PT_l_sole_x", double* %".1552"
  %".1554" = getelementptr inbounds double, double* %"P", i64 43
  store double %"d_l_thigh_y", double* %".1554"
  %".1556" = getelementptr inbounds double, double* %"P", i64 44
  store double %"PT_l_sole_z", double* %".1556"
  %".1558" = getelementptr inbounds double, double* %"V", i64 42
  store double %"V_0_15", double* %".1558"
  %".1560" = getelementptr inbounds double, double* %"V", i64 43
  store double              0x0, double* %".1560"
  %".1562" = getelementptr inbounds double, double* %"V", i64 44
  store double %"V_2_15", double* %".1562"
  %".1564" = getelementptr inbounds double, double* %"OM", i64 42
  store double              0x0, double* %".1564"
  %".1566" = getelementptr inbounds double, double* %"OM", i64 43
  store double %"OM_LAnkSag_y", double* %".1566"
  %".1568" = getelementptr inbounds double, double* %"OM", i64 44
  store double              0x0, double* %".1568"
  %".1570" = getelementptr inbounds double, double* %"R", i64 126
  store double %"W_LAnkSag_00", double* %".1570"
  %".1572" = getelementptr inbounds double, double* %"R", i64 127
  store double              0x0, double* %".1572"
  %".1574" = getelementptr inbounds double, double* %"R", i64 128
  store double %"W_LAnkSag_02", double* %".1574"
  %".1576" = getelementptr inbounds double, double* %"R", i64 129
  store double              0x0, double* %".1576"
  %".1578" = getelementptr inbounds double, double* %"R", i64 130
  store double 0x3ff0000000000000, double* %".1578"
  %".1580" = getelementptr inbounds double, double* %"R", i64 131
  store double              0x0, double* %".1580"
  %".1582" = getelementptr inbounds double, double* %"R", i64 132
  store double %"W_LAnkSag_20", double* %".1582"
  %".1584" = getelementptr inbounds double, double* %"R", i64 133
  store double              0x0, double* %".1584"
  %".1586" = getelementptr inbounds double, double* %"R", i64 134
  store double %"W_LAnkSag_22", double* %".1586"
  %".1588" = getelementptr inbounds double, double* %"JdQd", i64 84
  store double %"JdQd_0_12", double* %".1588"
  %".1590" = getelementptr inbounds double, double* %"JdQd", i64 85
  store double              0x0, double* %".1590"
  %".1592" = getelementptr inbounds double, double* %"JdQd", i64 86
  store double %"JdQd_2_12", double* %".1592"
  %".1594" = getelementptr inbounds double, double* %"JdQd", i64 87
  store double              0x0, double* %".1594"
  %".1596" = getelementptr inbounds double, double* %"JdQd", i64 88
  store double              0x0, double* %".1596"
  %".1598" = getelementptr inbounds double, double* %"JdQd", i64 89
  store double              0x0, double* %".1598"
  %".1600" = getelementptr inbounds double, double* %"J", i64 756
  store double 0x3ff0000000000000, double* %".1600"
  %".1602" = getelementptr inbounds double, double* %"J", i64 775
  store double 0x3ff0000000000000, double* %".1602"
  %".1604" = getelementptr inbounds double, double* %"J", i64 758
  store double %"J_14_0_2", double* %".1604"
  %".1606" = getelementptr inbounds double, double* %"J", i64 776
  store double %"J_14_2_2", double* %".1606"
  %".1608" = getelementptr inbounds double, double* %"J", i64 794
  store double 0x3ff0000000000000, double* %".1608"
  %".1610" = getelementptr inbounds double, double* %"J", i64 762
  store double %"J_14_0_6", double* %".1610"
  %".1612" = getelementptr inbounds double, double* %"J", i64 780
  store double %"J_14_2_6", double* %".1612"
  %".1614" = getelementptr inbounds double, double* %"J", i64 798
  store double 0x3ff0000000000000, double* %".1614"
  %".1616" = getelementptr inbounds double, double* %"J", i64 763
  store double %"J_14_0_7", double* %".1616"
  %".1618" = getelementptr inbounds double, double* %"J", i64 781
  store double %"J_14_2_7", double* %".1618"
  %".1620" = getelementptr inbounds double, double* %"J", i64 799
  store double 0x3ff0000000000000, double* %".1620"
  %".1622" = getelementptr inbounds double, double* %"J", i64 764
  store double %"J_14_0_8", double* %".1622"
  %".1624" = getelementptr inbounds double, double* %"J", i64 782
  store double %"J_14_2_8", double* %".1624"
  %".1626" = getelementptr inbounds double, double* %"J", i64 800
  store double 0x3ff0000000000000, double* %".1626"
  %".1628" = getelementptr inbounds double, double* %"J", i64 1
  store double              0x0, double* %".1628"
  %".1630" = getelementptr inbounds double, double* %"J", i64 2
  store double              0x0, double* %".1630"
  %".1632" = getelementptr inbounds double, double* %"J", i64 3
  store double              0x0, double* %".1632"
  %".1634" = getelementptr inbounds double, double* %"J", i64 4
  store double              0x0, double* %".1634"
  %".1636" = getelementptr inbounds double, double* %"J", i64 5
  store double              0x0, double* %".1636"
  %".1638" = getelementptr inbounds double, double* %"J", i64 6
  store double              0x0, double* %".1638"
  %".1640" = getelementptr inbounds double, double* %"J", i64 7
  store double              0x0, double* %".1640"
  %".1642" = getelementptr inbounds double, double* %"J", i64 8
  store double              0x0, double* %".1642"
  %".1644" = getelementptr inbounds double, double* %"J", i64 9
  store double              0x0, double* %".1644"
  %".1646" = getelementptr inbounds double, double* %"J", i64 10
  store double              0x0, double* %".1646"
  %".1648" = getelementptr inbounds double, double* %"J", i64 11
  store double              0x0, double* %".1648"
  %".1650" = getelementptr inbounds double, double* %"J", i64 12
  store double              0x0, double* %".1650"
  %".1652" = getelementptr inbounds double, double* %"J", i64 13
  store double              0x0, double* %".1652"
  %".1654" = getelementptr inbounds double, double* %"J", i64 14
  store double              0x0, double* %".1654"
  %".1656" = getelementptr inbounds double, double* %"J", i64 15
  store double              0x0, double* %".1656"
  %".1658" = getelementptr inbounds double, double* %"J", i64 16
  store double              0x0, double* %".1658"
  %".1660" = getelementptr inbounds double, double* %"J", i64 17
  store double              0x0, double* %".1660"
  %".1662" = getelementptr inbounds double, double* %"J", i64 18
  store double              0x0, double* %".1662"
  %".1664" = getelementptr inbounds double, double* %"J", i64 20
  store double              0x0, double* %".1664"
  %".1666" = getelementptr inbounds double, double* %"J", i64 21
  store double              0x0, double* %".1666"
  %".1668" = getelementptr inbounds double, double* %"J", i64 22
  store double              0x0, double* %".1668"
  %".1670" = getelementptr inbounds double, double* %"J", i64 23
  store double              0x0, double* %".1670"
  %".1672" = getelementptr inbounds double, double* %"J", i64 24
  store double              0x0, double* %".1672"
  %".1674" = getelementptr inbounds double, double* %"J", i64 25
  store double              0x0, double* %".1674"
  %".1676" = getelementptr inbounds double, double* %"J", i64 26
  store double              0x0, double* %".1676"
  %".1678" = getelementptr inbounds double, double* %"J", i64 27
  store double              0x0, double* %".1678"
  %".1680" = getelementptr inbounds double, double* %"J", i64 28
  store double              0x0, double* %".1680"
  %".1682" = getelementptr inbounds double, double* %"J", i64 29
  store double              0x0, double* %".1682"
  %".1684" = getelementptr inbounds double, double* %"J", i64 30
  store double              0x0, double* %".1684"
  %".1686" = getelementptr inbounds double, double* %"J", i64 31
  store double              0x0, double* %".1686"
  %".1688" = getelementptr inbounds double, double* %"J", i64 32
  store double              0x0, double* %".1688"
  %".1690" = getelementptr inbounds double, double* %"J", i64 33
  store double              0x0, double* %".1690"
  %".1692" = getelementptr inbounds double, double* %"J", i64 34
  store double              0x0, double* %".1692"
  %".1694" = getelementptr inbounds double, double* %"J", i64 35
  store double              0x0, double* %".1694"
  %".1696" = getelementptr inbounds double, double* %"J", i64 36
  store double              0x0, double* %".1696"
  %".1698" = getelementptr inbounds double, double* %"J", i64 37
  store double              0x0, double* %".1698"
  %".1700" = getelementptr inbounds double, double* %"J", i64 39
  store double              0x0, double* %".1700"
  %".1702" = getelementptr inbounds double, double* %"J", i64 40
  store double              0x0, double* %".1702"
  %".1704" = getelementptr inbounds double, double* %"J", i64 41
  store double              0x0, double* %".1704"
  %".1706" = getelementptr inbounds double, double* %"J", i64 42
  store double              0x0, double* %".1706"
  %".1708" = getelementptr inbounds double, double* %"J", i64 43
  store double              0x0, double* %".1708"
  %".1710" = getelementptr inbounds double, double* %"J", i64 44
  store double              0x0, double* %".1710"
  %".1712" = getelementptr inbounds double, double* %"J", i64 45
  store double              0x0, double* %".1712"
  %".1714" = getelementptr inbounds double, double* %"J", i64 46
  store double              0x0, double* %".1714"
  %".1716" = getelementptr inbounds double, double* %"J", i64 47
  store double              0x0, double* %".1716"
  %".1718" = getelementptr inbounds double, double* %"J", i64 48
  store double              0x0, double* %".1718"
  %".1720" = getelementptr inbounds double, double* %"J", i64 49
  store double              0x0, double* %".1720"
  %".1722" = getelementptr inbounds double, double* %"J", i64 50
  store double              0x0, double* %".1722"
  %".1724" = getelementptr inbounds double, double* %"J", i64 51
  store double              0x0, double* %".1724"
  %".1726" = getelementptr inbounds double, double* %"J", i64 52
  store double              0x0, double* %".1726"
  %".1728" = getelementptr inbounds double, double* %"J", i64 53
  store double              0x0, double* %".1728"
  %".1730" = getelementptr inbounds double, double* %"J", i64 55
  store double              0x0, double* %".1730"
  %".1732" = getelementptr inbounds double, double* %"J", i64 57
  store double              0x0, double* %".1732"
  %".1734" = getelementptr inbounds double, double* %"J", i64 58
  store double              0x0, double* %".1734"
  %".1736" = getelementptr inbounds double, double* %"J", i64 59
  store double              0x0, double* %".1736"
  %".1738" = getelementptr inbounds double, double* %"J", i64 60
  store double              0x0, double* %".1738"
  %".1740" = getelementptr inbounds double, double* %"J", i64 61
  store double              0x0, double* %".1740"
  %".1742" = getelementptr inbounds double, double* %"J", i64 62
  store double              0x0, double* %".1742"
  %".1744" = getelementptr inbounds double, double* %"J", i64 63
  store double              0x0, double* %".1744"
  %".1746" = getelementptr inbounds double, double* %"J", i64 64
  store double              0x0, double* %".1746"
  %".1748" = getelementptr inbounds double, double* %"J", i64 65
  store double              0x0, double* %".1748"
  %".1750" = getelementptr inbounds double, double* %"J", i64 66
  store double              0x0, double* %".1750"
  %".1752" = getelementptr inbounds double, double* %"J", i64 67
  store double              0x0, double* %".1752"
  %".1754" = getelementptr inbounds double, double* %"J", i64 68
  store double              0x0, double* %".1754"
  %".1756" = getelementptr inbounds double, double* %"J", i64 69
  store double              0x0, double* %".1756"
  %".1758" = getelementptr inbounds double, double* %"J", i64 70
  store double              0x0, double* %".1758"
  %".1760" = getelementptr inbounds double, double* %"J", i64 71
  store double              0x0, double* %".1760"
  %".1762" = getelementptr inbounds double, double* %"J", i64 72
  store double              0x0, double* %".1762"
  %".1764" = getelementptr inbounds double, double* %"J", i64 75
  store double              0x0, double* %".1764"
  %".1766" = getelementptr inbounds double, double* %"J", i64 76
  store double              0x0, double* %".1766"
  %".1768" = getelementptr inbounds double, double* %"J", i64 77
  store double              0x0, double* %".1768"
  %".1770" = getelementptr inbounds double, double* %"J", i64 78
  store double              0x0, double* %".1770"
  %".1772" = getelementptr inbounds double, double* %"J", i64 79
  store double              0x0, double* %".1772"
  %".1774" = getelementptr inbounds double, double* %"J", i64 80
  store double              0x0, double* %".1774"
  %".1776" = getelementptr inbounds double, double* %"J", i64 81
  store double              0x0, double* %".1776"
  %".1778" = getelementptr inbounds double, double* %"J", i64 82
  store double              0x0, double* %".1778"
  %".1780" = getelementptr inbounds double, double* %"J", i64 83
  store double              0x0, double* %".1780"
  %".1782" = getelementptr inbounds double, double* %"J", i64 84
  store double              0x0, double* %".1782"
  %".1784" = getelementptr inbounds double, double* %"J", i64 85
  store double              0x0, double* %".1784"
  %".1786" = getelementptr inbounds double, double* %"J", i64 86
  store double              0x0, double* %".1786"
  %".1788" = getelementptr inbounds double, double* %"J", i64 87
  store double              0x0, double* %".1788"
  %".1790" = getelementptr inbounds double, double* %"J", i64 88
  store double              0x0, double* %".1790"
  %".1792" = getelementptr inbounds double, double* %"J", i64 89
  store double              0x0, double* %".1792"
  %".1794" = getelementptr inbounds double, double* %"J", i64 90
  store double              0x0, double* %".1794"
  %".1796" = getelementptr inbounds double, double* %"J", i64 91
  store double              0x0, double* %".1796"
  %".1798" = getelementptr inbounds double, double* %"J", i64 93
  store double              0x0, double* %".1798"
  %".1800" = getelementptr inbounds double, double* %"J", i64 94
  store double              0x0, double* %".1800"
  %".1802" = getelementptr inbounds double, double* %"J", i64 95
  store double              0x0, double* %".1802"
  %".1804" = getelementptr inbounds double, double* %"J", i64 96
  store double              0x0, double* %".1804"
  %".1806" = getelementptr inbounds double, double* %"J", i64 97
  store double              0x0, double* %".1806"
  %".1808" = getelementptr inbounds double, double* %"J", i64 98
  store double              0x0, double* %".1808"
  %".1810" = getelementptr inbounds double, double* %"J", i64 99
  store double              0x0, double* %".1810"
  %".1812" = getelementptr inbounds double, double* %"J", i64 100
  store double              0x0, double* %".1812"
  %".1814" = getelementptr inbounds double, double* %"J", i64 101
  store double              0x0, double* %".1814"
  %".1816" = getelementptr inbounds double, double* %"J", i64 102
  store double              0x0, double* %".1816"
  %".1818" = getelementptr inbounds double, double* %"J", i64 103
  store double              0x0, double* %".1818"
  %".1820" = getelementptr inbounds double, double* %"J", i64 104
  store double              0x0, double* %".1820"
  %".1822" = getelementptr inbounds double, double* %"J", i64 105
  store double              0x0, double* %".1822"
  %".1824" = getelementptr inbounds double, double* %"J", i64 106
  store double              0x0, double* %".1824"
  %".1826" = getelementptr inbounds double, double* %"J", i64 107
  store double              0x0, double* %".1826"
  %".1828" = getelementptr inbounds double, double* %"J", i64 109
  store double              0x0, double* %".1828"
  %".1830" = getelementptr inbounds double, double* %"J", i64 111
  store double              0x0, double* %".1830"
  %".1832" = getelementptr inbounds double, double* %"J", i64 112
  store double              0x0, double* %".1832"
  %".1834" = getelementptr inbounds double, double* %"J", i64 113
  store double              0x0, double* %".1834"
  %".1836" = getelementptr inbounds double, double* %"J", i64 114
  store double              0x0, double* %".1836"
  %".1838" = getelementptr inbounds double, double* %"J", i64 115
  store double              0x0, double* %".1838"
  %".1840" = getelementptr inbounds double, double* %"J", i64 116
  store double              0x0, double* %".1840"
  %".1842" = getelementptr inbounds double, double* %"J", i64 117
  store double              0x0, double* %".1842"
  %".1844" = getelementptr inbounds double, double* %"J", i64 118
  store double              0x0, double* %".1844"
  %".1846" = getelementptr inbounds double, double* %"J", i64 119
  store double              0x0, double* %".1846"
  %".1848" = getelementptr inbounds double, double* %"J", i64 120
  store double              0x0, double* %".1848"
  %".1850" = getelementptr inbounds double, double* %"J", i64 121
  store double              0x0, double* %".1850"
  %".1852" = getelementptr inbounds double, double* %"J", i64 122
  store double              0x0, double* %".1852"
  %".1854" = getelementptr inbounds double, double* %"J", i64 123
  store double              0x0, double* %".1854"
  %".1856" = getelementptr inbounds double, double* %"J", i64 124
  store double              0x0, double* %".1856"
  %".1858" = getelementptr inbounds double, double* %"J", i64 125
  store double              0x0, double* %".1858"
  %".1860" = getelementptr inbounds double, double* %"J", i64 126
  store double              0x0, double* %".1860"
  %".1862" = getelementptr inbounds double, double* %"J", i64 129
  store double              0x0, double* %".1862"
  %".1864" = getelementptr inbounds double, double* %"J", i64 130
  store double              0x0, double* %".1864"
  %".1866" = getelementptr inbounds double, double* %"J", i64 131
  store double              0x0, double* %".1866"
  %".1868" = getelementptr inbounds double, double* %"J", i64 132
  store double              0x0, double* %".1868"
  %".1870" = getelementptr inbounds double, double* %"J", i64 133
  store double              0x0, double* %".1870"
  %".1872" = getelementptr inbounds double, double* %"J", i64 134
  store double              0x0, double* %".1872"
  %".1874" = getelementptr inbounds double, double* %"J", i64 135
  store double              0x0, double* %".1874"
  %".1876" = getelementptr inbounds double, double* %"J", i64 136
  store double              0x0, double* %".1876"
  %".1878" = getelementptr inbounds double, double* %"J", i64 137
  store double              0x0, double* %".1878"
  %".1880" = getelementptr inbounds double, double* %"J", i64 138
  store double              0x0, double* %".1880"
  %".1882" = getelementptr inbounds double, double* %"J", i64 139
  store double              0x0, double* %".1882"
  %".1884" = getelementptr inbounds double, double* %"J", i64 140
  store double              0x0, double* %".1884"
  %".1886" = getelementptr inbounds double, double* %"J", i64 141
  store double              0x0, double* %".1886"
  %".1888" = getelementptr inbounds double, double* %"J", i64 142
  store double              0x0, double* %".1888"
  %".1890" = getelementptr inbounds double, double* %"J", i64 143
  store double              0x0, double* %".1890"
  %".1892" = getelementptr inbounds double, double* %"J", i64 144
  store double              0x0, double* %".1892"
  %".1894" = getelementptr inbounds double, double* %"J", i64 145
  store double              0x0, double* %".1894"
  %".1896" = getelementptr inbounds double, double* %"J", i64 147
  store double              0x0, double* %".1896"
  %".1898" = getelementptr inbounds double, double* %"J", i64 148
  store double              0x0, double* %".1898"
  %".1900" = getelementptr inbounds double, double* %"J", i64 149
  store double              0x0, double* %".1900"
  %".1902" = getelementptr inbounds double, double* %"J", i64 150
  store double              0x0, double* %".1902"
  %".1904" = getelementptr inbounds double, double* %"J", i64 151
  store double              0x0, double* %".1904"
  %".1906" = getelementptr inbounds double, double* %"J", i64 152
  store double              0x0, double* %".1906"
  %".1908" = getelementptr inbounds double, double* %"J", i64 153
  store double              0x0, double* %".1908"
  %".1910" = getelementptr inbounds double, double* %"J", i64 154
  store double              0x0, double* %".1910"
  %".1912" = getelementptr inbounds double, double* %"J", i64 155
  store double              0x0, double* %".1912"
  %".1914" = getelementptr inbounds double, double* %"J", i64 156
  store double              0x0, double* %".1914"
  %".1916" = getelementptr inbounds double, double* %"J", i64 157
  store double              0x0, double* %".1916"
  %".1918" = getelementptr inbounds double, double* %"J", i64 158
  store double              0x0, double* %".1918"
  %".1920" = getelementptr inbounds double, double* %"J", i64 159
  store double              0x0, double* %".1920"
  %".1922" = getelementptr inbounds double, double* %"J", i64 160
  store double              0x0, double* %".1922"
  %".1924" = getelementptr inbounds double, double* %"J", i64 161
  store double              0x0, double* %".1924"
  %".1926" = getelementptr inbounds double, double* %"J", i64 163
  store double              0x0, double* %".1926"
  %".1928" = getelementptr inbounds double, double* %"J", i64 164
  store double              0x0, double* %".1928"
  %".1930" = getelementptr inbounds double, double* %"J", i64 165
  store double              0x0, double* %".1930"
  %".1932" = getelementptr inbounds double, double* %"J", i64 166
  store double              0x0, double* %".1932"
  %".1934" = getelementptr inbounds double, double* %"J", i64 167
  store double              0x0, double* %".1934"
  %".1936" = getelementptr inbounds double, double* %"J", i64 168
  store double              0x0, double* %".1936"
  %".1938" = getelementptr inbounds double, double* %"J", i64 169
  store double              0x0, double* %".1938"
  %".1940" = getelementptr inbounds double, double* %"J", i64 170
  store double              0x0, double* %".1940"
  %".1942" = getelementptr inbounds double, double* %"J", i64 171
  store double              0x0, double* %".1942"
  %".1944" = getelementptr inbounds double, double* %"J", i64 172
  store double              0x0, double* %".1944"
  %".1946" = getelementptr inbounds double, double* %"J", i64 173
  store double              0x0, double* %".1946"
  %".1948" = getelementptr inbounds double, double* %"J", i64 174
  store double              0x0, double* %".1948"
  %".1950" = getelementptr inbounds double, double* %"J", i64 175
  store double              0x0, double* %".1950"
  %".1952" = getelementptr inbounds double, double* %"J", i64 176
  store double              0x0, double* %".1952"
  %".1954" = getelementptr inbounds double, double* %"J", i64 177
  store double              0x0, double* %".1954"
  %".1956" = getelementptr inbounds double, double* %"J", i64 178
  store double              0x0, double* %".1956"
  %".1958" = getelementptr inbounds double, double* %"J", i64 179
  store double              0x0, double* %".1958"
  %".1960" = getelementptr inbounds double, double* %"J", i64 180
  store double              0x0, double* %".1960"
  %".1962" = getelementptr inbounds double, double* %"J", i64 182
  store double              0x0, double* %".1962"
  %".1964" = getelementptr inbounds double, double* %"J", i64 183
  store double              0x0, double* %".1964"
  %".1966" = getelementptr inbounds double, double* %"J", i64 184
  store double              0x0, double* %".1966"
  %".1968" = getelementptr inbounds double, double* %"J", i64 185
  store double              0x0, double* %".1968"
  %".1970" = getelementptr inbounds double, double* %"J", i64 186
  store double              0x0, double* %".1970"
  %".1972" = getelementptr inbounds double, double* %"J", i64 187
  store double              0x0, double* %".1972"
  %".1974" = getelementptr inbounds double, double* %"J", i64 188
  store double              0x0, double* %".1974"
  %".1976" = getelementptr inbounds double, double* %"J", i64 189
  store double              0x0, double* %".1976"
  %".1978" = getelementptr inbounds double, double* %"J", i64 190
  store double              0x0, double* %".1978"
  %".1980" = getelementptr inbounds double, double* %"J", i64 191
  store double              0x0, double* %".1980"
  %".1982" = getelementptr inbounds double, double* %"J", i64 192
  store double              0x0, double* %".1982"
  %".1984" = getelementptr inbounds double, double* %"J", i64 193
  store double              0x0, double* %".1984"
  %".1986" = getelementptr inbounds double, double* %"J", i64 194
  store double              0x0, double* %".1986"
  %".1988" = getelementptr inbounds double, double* %"J", i64 195
  store double              0x0, double* %".1988"
  %".1990" = getelementptr inbounds double, double* %"J", i64 196
  store double              0x0, double* %".1990"
  %".1992" = getelementptr inbounds double, double* %"J", i64 197
  store double              0x0, double* %".1992"
  %".1994" = getelementptr inbounds double, double* %"J", i64 198
  store double              0x0, double* %".1994"
  %".1996" = getelementptr inbounds double, double* %"J", i64 199
  store double              0x0, double* %".1996"
  %".1998" = getelementptr inbounds double, double* %"J", i64 202
  store double              0x0, double* %".1998"
  %".2000" = getelementptr inbounds double, double* %"J", i64 203
  store double              0x0, double* %".2000"
  %".2002" = getelementptr inbounds double, double* %"J", i64 204
  store double              0x0, double* %".2002"
  %".2004" = getelementptr inbounds double, double* %"J", i64 205
  store double              0x0, double* %".2004"
  %".2006" = getelementptr inbounds double, double* %"J", i64 206
  store double              0x0, double* %".2006"
  %".2008" = getelementptr inbounds double, double* %"J", i64 207
  store double              0x0, double* %".2008"
  %".2010" = getelementptr inbounds double, double* %"J", i64 208
  store double              0x0, double* %".2010"
  %".2012" = getelementptr inbounds double, double* %"J", i64 209
  store double              0x0, double* %".2012"
  %".2014" = getelementptr inbounds double, double* %"J", i64 210
  store double              0x0, double* %".2014"
  %".2016" = getelementptr inbounds double, double* %"J", i64 211
  store double              0x0, double* %".2016"
  %".2018" = getelementptr inbounds double, double* %"J", i64 212
  store double              0x0, double* %".2018"
  %".2020" = getelementptr inbounds double, double* %"J", i64 213
  store double              0x0, double* %".2020"
  %".2022" = getelementptr inbounds double, double* %"J", i64 214
  store double              0x0, double* %".2022"
  %".2024" = getelementptr inbounds double, double* %"J", i64 215
  store double              0x0, double* %".2024"
  %".2026" = getelementptr inbounds double, double* %"J", i64 217
  store double              0x0, double* %".2026"
  %".2028" = getelementptr inbounds double, double* %"J", i64 220
  store double              0x0, double* %".2028"
  %".2030" = getelementptr inbounds double, double* %"J", i64 221
  store double              0x0, double* %".2030"
  %".2032" = getelementptr inbounds double, double* %"J", i64 222
  store double              0x0, double* %".2032"
  %".2034" = getelementptr inbounds double, double* %"J", i64 223
  store double              0x0, double* %".2034"
  %".2036" = getelementptr inbounds double, double* %"J", i64 224
  store double              0x0, double* %".2036"
  %".2038" = getelementptr inbounds double, double* %"J", i64 225
  store double              0x0, double* %".2038"
  %".2040" = getelementptr inbounds double, double* %"J", i64 226
  store double              0x0, double* %".2040"
  %".2042" = getelementptr inbounds double, double* %"J", i64 227
  store double              0x0, double* %".2042"
  %".2044" = getelementptr inbounds double, double* %"J", i64 228
  store double              0x0, double* %".2044"
  %".2046" = getelementptr inbounds double, double* %"J", i64 229
  store double              0x0, double* %".2046"
  %".2048" = getelementptr inbounds double, double* %"J", i64 230
  store double              0x0, double* %".2048"
  %".2050" = getelementptr inbounds double, double* %"J", i64 231
  store double              0x0, double* %".2050"
  %".2052" = getelementptr inbounds double, double* %"J", i64 232
  store double              0x0, double* %".2052"
  %".2054" = getelementptr inbounds double, double* %"J", i64 233
  store double              0x0, double* %".2054"
  %".2056" = getelementptr inbounds double, double* %"J", i64 234
  store double              0x0, double* %".2056"
  %".2058" = getelementptr inbounds double, double* %"J", i64 238
  store double              0x0, double* %".2058"
  %".2060" = getelementptr inbounds double, double* %"J", i64 239
  store double              0x0, double* %".2060"
  %".2062" = getelementptr inbounds double, double* %"J", i64 240
  store double              0x0, double* %".2062"
  %".2064" = getelementptr inbounds double, double* %"J", i64 241
  store double              0x0, double* %".2064"
  %".2066" = getelementptr inbounds double, double* %"J", i64 242
  store double              0x0, double* %".2066"
  %".2068" = getelementptr inbounds double, double* %"J", i64 243
  store double              0x0, double* %".2068"
  %".2070" = getelementptr inbounds double, double* %"J", i64 244
  store double              0x0, double* %".2070"
  %".2072" = getelementptr inbounds double, double* %"J", i64 245
  store double              0x0, double* %".2072"
  %".2074" = getelementptr inbounds double, double* %"J", i64 246
  store double              0x0, double* %".2074"
  %".2076" = getelementptr inbounds double, double* %"J", i64 247
  store double              0x0, double* %".2076"
  %".2078" = getelementptr inbounds double, double* %"J", i64 248
  store double              0x0, double* %".2078"
  %".2080" = getelementptr inbounds double, double* %"J", i64 249
  store double              0x0, double* %".2080"
  %".2082" = getelementptr inbounds double, double* %"J", i64 250
  store double              0x0, double* %".2082"
  %".2084" = getelementptr inbounds double, double* %"J", i64 251
  store double              0x0, double* %".2084"
  %".2086" = getelementptr inbounds double, double* %"J", i64 252
  store double              0x0, double* %".2086"
  %".2088" = getelementptr inbounds double, double* %"J", i64 253
  store double              0x0, double* %".2088"
  %".2090" = getelementptr inbounds double, double* %"J", i64 257
  store double              0x0, double* %".2090"
  %".2092" = getelementptr inbounds double, double* %"J", i64 258
  store double              0x0, double* %".2092"
  %".2094" = getelementptr inbounds double, double* %"J", i64 259
  store double              0x0, double* %".2094"
  %".2096" = getelementptr inbounds double, double* %"J", i64 260
  store double              0x0, double* %".2096"
  %".2098" = getelementptr inbounds double, double* %"J", i64 261
  store double              0x0, double* %".2098"
  %".2100" = getelementptr inbounds double, double* %"J", i64 262
  store double              0x0, double* %".2100"
  %".2102" = getelementptr inbounds double, double* %"J", i64 263
  store double              0x0, double* %".2102"
  %".2104" = getelementptr inbounds double, double* %"J", i64 264
  store double              0x0, double* %".2104"
  %".2106" = getelementptr inbounds double, double* %"J", i64 265
  store double              0x0, double* %".2106"
  %".2108" = getelementptr inbounds double, double* %"J", i64 266
  store double              0x0, double* %".2108"
  %".2110" = getelementptr inbounds double, double* %"J", i64 267
  store double              0x0, double* %".2110"
  %".2112" = getelementptr inbounds double, double* %"J", i64 268
  store double              0x0, double* %".2112"
  %".2114" = getelementptr inbounds double, double* %"J", i64 269
  store double              0x0, double* %".2114"
  %".2116" = getelementptr inbounds double, double* %"J", i64 271
  store double              0x0, double* %".2116"
  %".2118" = getelementptr inbounds double, double* %"J", i64 275
  store double              0x0, double* %".2118"
  %".2120" = getelementptr inbounds double, double* %"J", i64 276
  store double              0x0, double* %".2120"
  %".2122" = getelementptr inbounds double, double* %"J", i64 277
  store double              0x0, double* %".2122"
  %".2124" = getelementptr inbounds double, double* %"J", i64 278
  store double              0x0, double* %".2124"
  %".2126" = getelementptr inbounds double, double* %"J", i64 279
  store double              0x0, double* %".2126"
  %".2128" = getelementptr inbounds double, double* %"J", i64 280
  store double              0x0, double* %".2128"
  %".2130" = getelementptr inbounds double, double* %"J", i64 281
  store double              0x0, double* %".2130"
  %".2132" = getelementptr inbounds double, double* %"J", i64 282
  store double              0x0, double* %".2132"
  %".2134" = getelementptr inbounds double, double* %"J", i64 283
  store double              0x0, double* %".2134"
  %".2136" = getelementptr inbounds double, double* %"J", i64 284
  store double              0x0, double* %".2136"
  %".2138" = getelementptr inbounds double, double* %"J", i64 285
  store double              0x0, double* %".2138"
  %".2140" = getelementptr inbounds double, double* %"J", i64 286
  store double              0x0, double* %".2140"
  %".2142" = getelementptr inbounds double, double* %"J", i64 287
  store double              0x0, double* %".2142"
  %".2144" = getelementptr inbounds double, double* %"J", i64 288
  store double              0x0, double* %".2144"
  %".2146" = getelementptr inbounds double, double* %"J", i64 293
  store double              0x0, double* %".2146"
  %".2148" = getelementptr inbounds double, double* %"J", i64 294
  store double              0x0, double* %".2148"
  %".2150" = getelementptr inbounds double, double* %"J", i64 295
  store double              0x0, double* %".2150"
  %".2152" = getelementptr inbounds double, double* %"J", i64 296
  store double              0x0, double* %".2152"
  %".2154" = getelementptr inbounds double, double* %"J", i64 297
  store double              0x0, double* %".2154"
  %".2156" = getelementptr inbounds double, double* %"J", i64 298
  store double              0x0, double* %".2156"
  %".2158" = getelementptr inbounds double, double* %"J", i64 299
  store double              0x0, double* %".2158"
  %".2160" = getelementptr inbounds double, double* %"J", i64 300
  store double              0x0, double* %".2160"
  %".2162" = getelementptr inbounds double, double* %"J", i64 301
  store double              0x0, double* %".2162"
  %".2164" = getelementptr inbounds double, double* %"J", i64 302
  store double              0x0, double* %".2164"
  %".2166" = getelementptr inbounds double, double* %"J", i64 303
  store double              0x0, double* %".2166"
  %".2168" = getelementptr inbounds double, double* %"J", i64 304
  store double              0x0, double* %".2168"
  %".2170" = getelementptr inbounds double, double* %"J", i64 305
  store double              0x0, double* %".2170"
  %".2172" = getelementptr inbounds double, double* %"J", i64 306
  store double              0x0, double* %".2172"
  %".2174" = getelementptr inbounds double, double* %"J", i64 307
  store double              0x0, double* %".2174"
  %".2176" = getelementptr inbounds double, double* %"J", i64 312
  store double              0x0, double* %".2176"
  %".2178" = getelementptr inbounds double, double* %"J", i64 313
  store double              0x0, double* %".2178"
  %".2180" = getelementptr inbounds double, double* %"J", i64 314
  store double              0x0, double* %".2180"
  %".2182" = getelementptr inbounds double, double* %"J", i64 315
  store double              0x0, double* %".2182"
  %".2184" = getelementptr inbounds double, double* %"J", i64 316
  store double              0x0, double* %".2184"
  %".2186" = getelementptr inbounds double, double* %"J", i64 317
  store double              0x0, double* %".2186"
  %".2188" = getelementptr inbounds double, double* %"J", i64 318
  store double              0x0, double* %".2188"
  %".2190" = getelementptr inbounds double, double* %"J", i64 319
  store double              0x0, double* %".2190"
  %".2192" = getelementptr inbounds double, double* %"J", i64 320
  store double              0x0, double* %".2192"
  %".2194" = getelementptr inbounds double, double* %"J", i64 321
  store double              0x0, double* %".2194"
  %".2196" = getelementptr inbounds double, double* %"J", i64 322
  store double              0x0, double* %".2196"
  %".2198" = getelementptr inbounds double, double* %"J", i64 323
  store double              0x0, double* %".2198"
  %".2200" = getelementptr inbounds double, double* %"J", i64 325
  store double              0x0, double* %".2200"
  %".2202" = getelementptr inbounds double, double* %"J", i64 330
  store double              0x0, double* %".2202"
  %".2204" = getelementptr inbounds double, double* %"J", i64 331
  store double              0x0, double* %".2204"
  %".2206" = getelementptr inbounds double, double* %"J", i64 332
  store double              0x0, double* %".2206"
  %".2208" = getelementptr inbounds double, double* %"J", i64 333
  store double              0x0, double* %".2208"
  %".2210" = getelementptr inbounds double, double* %"J", i64 334
  store double              0x0, double* %".2210"
  %".2212" = getelementptr inbounds double, double* %"J", i64 335
  store double              0x0, double* %".2212"
  %".2214" = getelementptr inbounds double, double* %"J", i64 336
  store double              0x0, double* %".2214"
  %".2216" = getelementptr inbounds double, double* %"J", i64 337
  store double              0x0, double* %".2216"
  %".2218" = getelementptr inbounds double, double* %"J", i64 338
  store double              0x0, double* %".2218"
  %".2220" = getelementptr inbounds double, double* %"J", i64 339
  store double              0x0, double* %".2220"
  %".2222" = getelementptr inbounds double, double* %"J", i64 340
  store double              0x0, double* %".2222"
  %".2224" = getelementptr inbounds double, double* %"J", i64 341
  store double              0x0, double* %".2224"
  %".2226" = getelementptr inbounds double, double* %"J", i64 342
  store double              0x0, double* %".2226"
  %".2228" = getelementptr inbounds double, double* %"J", i64 348
  store double              0x0, double* %".2228"
  %".2230" = getelementptr inbounds double, double* %"J", i64 349
  store double              0x0, double* %".2230"
  %".2232" = getelementptr inbounds double, double* %"J", i64 350
  store double              0x0, double* %".2232"
  %".2234" = getelementptr inbounds double, double* %"J", i64 351
  store double              0x0, double* %".2234"
  %".2236" = getelementptr inbounds double, double* %"J", i64 352
  store double              0x0, double* %".2236"
  %".2238" = getelementptr inbounds double, double* %"J", i64 353
  store double              0x0, double* %".2238"
  %".2240" = getelementptr inbounds double, double* %"J", i64 354
  store double              0x0, double* %".2240"
  %".2242" = getelementptr inbounds double, double* %"J", i64 355
  store double              0x0, double* %".2242"
  %".2244" = getelementptr inbounds double, double* %"J", i64 356
  store double              0x0, double* %".2244"
  %".2246" = getelementptr inbounds double, double* %"J", i64 357
  store double              0x0, double* %".2246"
  %".2248" = getelementptr inbounds double, double* %"J", i64 358
  store double              0x0, double* %".2248"
  %".2250" = getelementptr inbounds double, double* %"J", i64 359
  store double              0x0, double* %".2250"
  %".2252" = getelementptr inbounds double, double* %"J", i64 360
  store double              0x0, double* %".2252"
  %".2254" = getelementptr inbounds double, double* %"J", i64 361
  store double              0x0, double* %".2254"
  %".2256" = getelementptr inbounds double, double* %"J", i64 366
  store double              0x0, double* %".2256"
  %".2258" = getelementptr inbounds double, double* %"J", i64 367
  store double              0x0, double* %".2258"
  %".2260" = getelementptr inbounds double, double* %"J", i64 368
  store double              0x0, double* %".2260"
  %".2262" = getelementptr inbounds double, double* %"J", i64 369
  store double              0x0, double* %".2262"
  %".2264" = getelementptr inbounds double, double* %"J", i64 370
  store double              0x0, double* %".2264"
  %".2266" = getelementptr inbounds double, double* %"J", i64 371
  store double              0x0, double* %".2266"
  %".2268" = getelementptr inbounds double, double* %"J", i64 372
  store double              0x0, double* %".2268"
  %".2270" = getelementptr inbounds double, double* %"J", i64 373
  store double              0x0, double* %".2270"
  %".2272" = getelementptr inbounds double, double* %"J", i64 374
  store double              0x0, double* %".2272"
  %".2274" = getelementptr inbounds double, double* %"J", i64 375
  store double              0x0, double* %".2274"
  %".2276" = getelementptr inbounds double, double* %"J", i64 376
  store double              0x0, double* %".2276"
  %".2278" = getelementptr inbounds double, double* %"J", i64 377
  store double              0x0, double* %".2278"
  %".2280" = getelementptr inbounds double, double* %"J", i64 379
  store double              0x0, double* %".2280"
  %".2282" = getelementptr inbounds double, double* %"J", i64 384
  store double              0x0, double* %".2282"
  %".2284" = getelementptr inbounds double, double* %"J", i64 385
  store double              0x0, double* %".2284"
  %".2286" = getelementptr inbounds double, double* %"J", i64 386
  store double              0x0, double* %".2286"
  %".2288" = getelementptr inbounds double, double* %"J", i64 387
  store double              0x0, double* %".2288"
  %".2290" = getelementptr inbounds double, double* %"J", i64 388
  store double              0x0, double* %".2290"
  %".2292" = getelementptr inbounds double, double* %"J", i64 389
  store double              0x0, double* %".2292"
  %".2294" = getelementptr inbounds double, double* %"J", i64 390
  store double              0x0, double* %".2294"
  %".2296" = getelementptr inbounds double, double* %"J", i64 391
  store double              0x0, double* %".2296"
  %".2298" = getelementptr inbounds double, double* %"J", i64 392
  store double              0x0, double* %".2298"
  %".2300" = getelementptr inbounds double, double* %"J", i64 393
  store double              0x0, double* %".2300"
  %".2302" = getelementptr inbounds double, double* %"J", i64 394
  store double              0x0, double* %".2302"
  %".2304" = getelementptr inbounds double, double* %"J", i64 395
  store double              0x0, double* %".2304"
  %".2306" = getelementptr inbounds double, double* %"J", i64 396
  store double              0x0, double* %".2306"
  %".2308" = getelementptr inbounds double, double* %"J", i64 402
  store double              0x0, double* %".2308"
  %".2310" = getelementptr inbounds double, double* %"J", i64 403
  store double              0x0, double* %".2310"
  %".2312" = getelementptr inbounds double, double* %"J", i64 404
  store double              0x0, double* %".2312"
  %".2314" = getelementptr inbounds double, double* %"J", i64 405
  store double              0x0, double* %".2314"
  %".2316" = getelementptr inbounds double, double* %"J", i64 406
  store double              0x0, double* %".2316"
  %".2318" = getelementptr inbounds double, double* %"J", i64 407
  store double              0x0, double* %".2318"
  %".2320" = getelementptr inbounds double, double* %"J", i64 408
  store double              0x0, double* %".2320"
  %".2322" = getelementptr inbounds double, double* %"J", i64 409
  store double              0x0, double* %".2322"
  %".2324" = getelementptr inbounds double, double* %"J", i64 410
  store double              0x0, double* %".2324"
  %".2326" = getelementptr inbounds double, double* %"J", i64 411
  store double              0x0, double* %".2326"
  %".2328" = getelementptr inbounds double, double* %"J", i64 412
  store double              0x0, double* %".2328"
  %".2330" = getelementptr inbounds double, double* %"J", i64 413
  store double              0x0, double* %".2330"
  %".2332" = getelementptr inbounds double, double* %"J", i64 414
  store double              0x0, double* %".2332"
  %".2334" = getelementptr inbounds double, double* %"J", i64 415
  store double              0x0, double* %".2334"
  %".2336" = getelementptr inbounds double, double* %"J", i64 420
  store double              0x0, double* %".2336"
  %".2338" = getelementptr inbounds double, double* %"J", i64 421
  store double              0x0, double* %".2338"
  %".2340" = getelementptr inbounds double, double* %"J", i64 422
  store double              0x0, double* %".2340"
  %".2342" = getelementptr inbounds double, double* %"J", i64 423
  store double              0x0, double* %".2342"
  %".2344" = getelementptr inbounds double, double* %"J", i64 424
  store double              0x0, double* %".2344"
  %".2346" = getelementptr inbounds double, double* %"J", i64 425
  store double              0x0, double* %".2346"
  %".2348" = getelementptr inbounds double, double* %"J", i64 426
  store double              0x0, double* %".2348"
  %".2350" = getelementptr inbounds double, double* %"J", i64 427
  store double              0x0, double* %".2350"
  %".2352" = getelementptr inbounds double, double* %"J", i64 428
  store double              0x0, double* %".2352"
  %".2354" = getelementptr inbounds double, double* %"J", i64 429
  store double              0x0, double* %".2354"
  %".2356" = getelementptr inbounds double, double* %"J", i64 430
  store double              0x0, double* %".2356"
  %".2358" = getelementptr inbounds double, double* %"J", i64 431
  store double              0x0, double* %".2358"
  %".2360" = getelementptr inbounds double, double* %"J", i64 433
  store double              0x0, double* %".2360"
  %".2362" = getelementptr inbounds double, double* %"J", i64 438
  store double              0x0, double* %".2362"
  %".2364" = getelementptr inbounds double, double* %"J", i64 439
  store double              0x0, double* %".2364"
  %".2366" = getelementptr inbounds double, double* %"J", i64 440
  store double              0x0, double* %".2366"
  %".2368" = getelementptr inbounds double, double* %"J", i64 441
  store double              0x0, double* %".2368"
  %".2370" = getelementptr inbounds double, double* %"J", i64 442
  store double              0x0, double* %".2370"
  %".2372" = getelementptr inbounds double, double* %"J", i64 443
  store double              0x0, double* %".2372"
  %".2374" = getelementptr inbounds double, double* %"J", i64 444
  store double              0x0, double* %".2374"
  %".2376" = getelementptr inbounds double, double* %"J", i64 445
  store double              0x0, double* %".2376"
  %".2378" = getelementptr inbounds double, double* %"J", i64 446
  store double              0x0, double* %".2378"
  %".2380" = getelementptr inbounds double, double* %"J", i64 447
  store double              0x0, double* %".2380"
  %".2382" = getelementptr inbounds double, double* %"J", i64 448
  store double              0x0, double* %".2382"
  %".2384" = getelementptr inbounds double, double* %"J", i64 449
  store double              0x0, double* %".2384"
  %".2386" = getelementptr inbounds double, double* %"J", i64 450
  store double              0x0, double* %".2386"
  %".2388" = getelementptr inbounds double, double* %"J", i64 456
  store double              0x0, double* %".2388"
  %".2390" = getelementptr inbounds double, double* %"J", i64 457
  store double              0x0, double* %".2390"
  %".2392" = getelementptr inbounds double, double* %"J", i64 458
  store double              0x0, double* %".2392"
  %".2394" = getelementptr inbounds double, double* %"J", i64 459
  store double              0x0, double* %".2394"
  %".2396" = getelementptr inbounds double, double* %"J", i64 460
  store double              0x0, double* %".2396"
  %".2398" = getelementptr inbounds double, double* %"J", i64 461
  store double              0x0, double* %".2398"
  %".2400" = getelementptr inbounds double, double* %"J", i64 462
  store double              0x0, double* %".2400"
  %".2402" = getelementptr inbounds double, double* %"J", i64 463
  store double              0x0, double* %".2402"
  %".2404" = getelementptr inbounds double, double* %"J", i64 464
  store double              0x0, double* %".2404"
  %".2406" = getelementptr inbounds double, double* %"J", i64 465
  store double              0x0, double* %".2406"
  %".2408" = getelementptr inbounds double, double* %"J", i64 466
  store double              0x0, double* %".2408"
  %".2410" = getelementptr inbounds double, double* %"J", i64 467
  store double              0x0, double* %".2410"
  %".2412" = getelementptr inbounds double, double* %"J", i64 468
  store double              0x0, double* %".2412"
  %".2414" = getelementptr inbounds double, double* %"J", i64 469
  store double              0x0, double* %".2414"
  %".2416" = getelementptr inbounds double, double* %"J", i64 474
  store double              0x0, double* %".2416"
  %".2418" = getelementptr inbounds double, double* %"J", i64 475
  store double              0x0, double* %".2418"
  %".2420" = getelementptr inbounds double, double* %"J", i64 476
  store double              0x0, double* %".2420"
  %".2422" = getelementptr inbounds double, double* %"J", i64 477
  store double              0x0, double* %".2422"
  %".2424" = getelementptr inbounds double, double* %"J", i64 478
  store double              0x0, double* %".2424"
  %".2426" = getelementptr inbounds double, double* %"J", i64 479
  store double              0x0, double* %".2426"
  %".2428" = getelementptr inbounds double, double* %"J", i64 480
  store double              0x0, double* %".2428"
  %".2430" = getelementptr inbounds double, double* %"J", i64 481
  store double              0x0, double* %".2430"
  %".2432" = getelementptr inbounds double, double* %"J", i64 482
  store double              0x0, double* %".2432"
  %".2434" = getelementptr inbounds double, double* %"J", i64 483
  store double              0x0, double* %".2434"
  %".2436" = getelementptr inbounds double, double* %"J", i64 484
  store double              0x0, double* %".2436"
  %".2438" = getelementptr inbounds double, double* %"J", i64 485
  store double              0x0, double* %".2438"
  %".2440" = getelementptr inbounds double, double* %"J", i64 487
  store double              0x0, double* %".2440"
  %".2442" = getelementptr inbounds double, double* %"J", i64 488
  store double              0x0, double* %".2442"
  %".2444" = getelementptr inbounds double, double* %"J", i64 489
  store double              0x0, double* %".2444"
  %".2446" = getelementptr inbounds double, double* %"J", i64 490
  store double              0x0, double* %".2446"
  %".2448" = getelementptr inbounds double, double* %"J", i64 491
  store double              0x0, double* %".2448"
  %".2450" = getelementptr inbounds double, double* %"J", i64 492
  store double              0x0, double* %".2450"
  %".2452" = getelementptr inbounds double, double* %"J", i64 493
  store double              0x0, double* %".2452"
  %".2454" = getelementptr inbounds double, double* %"J", i64 494
  store double              0x0, double* %".2454"
  %".2456" = getelementptr inbounds double, double* %"J", i64 495
  store double              0x0, double* %".2456"
  %".2458" = getelementptr inbounds double, double* %"J", i64 496
  store double              0x0, double* %".2458"
  %".2460" = getelementptr inbounds double, double* %"J", i64 497
  store double              0x0, double* %".2460"
  %".2462" = getelementptr inbounds double, double* %"J", i64 498
  store double              0x0, double* %".2462"
  %".2464" = getelementptr inbounds double, double* %"J", i64 499
  store double              0x0, double* %".2464"
  %".2466" = getelementptr inbounds double, double* %"J", i64 500
  store double              0x0, double* %".2466"
  %".2468" = getelementptr inbounds double, double* %"J", i64 501
  store double              0x0, double* %".2468"
  %".2470" = getelementptr inbounds double, double* %"J", i64 502
  store double              0x0, double* %".2470"
  %".2472" = getelementptr inbounds double, double* %"J", i64 503
  store double              0x0, double* %".2472"
  %".2474" = getelementptr inbounds double, double* %"J", i64 504
  store double              0x0, double* %".2474"
  %".2476" = getelementptr inbounds double, double* %"J", i64 506
  store double              0x0, double* %".2476"
  %".2478" = getelementptr inbounds double, double* %"J", i64 507
  store double              0x0, double* %".2478"
  %".2480" = getelementptr inbounds double, double* %"J", i64 508
  store double              0x0, double* %".2480"
  %".2482" = getelementptr inbounds double, double* %"J", i64 509
  store double              0x0, double* %".2482"
  %".2484" = getelementptr inbounds double, double* %"J", i64 510
  store double              0x0, double* %".2484"
  %".2486" = getelementptr inbounds double, double* %"J", i64 511
  store double              0x0, double* %".2486"
  %".2488" = getelementptr inbounds double, double* %"J", i64 512
  store double              0x0, double* %".2488"
  %".2490" = getelementptr inbounds double, double* %"J", i64 513
  store double              0x0, double* %".2490"
  %".2492" = getelementptr inbounds double, double* %"J", i64 514
  store double              0x0, double* %".2492"
  %".2494" = getelementptr inbounds double, double* %"J", i64 515
  store double              0x0, double* %".2494"
  %".2496" = getelementptr inbounds double, double* %"J", i64 516
  store double              0x0, double* %".2496"
  %".2498" = getelementptr inbounds double, double* %"J", i64 517
  store double              0x0, double* %".2498"
  %".2500" = getelementptr inbounds double, double* %"J", i64 518
  store double              0x0, double* %".2500"
  %".2502" = getelementptr inbounds double, double* %"J", i64 519
  store double              0x0, double* %".2502"
  %".2504" = getelementptr inbounds double, double* %"J", i64 520
  store double              0x0, double* %".2504"
  %".2506" = getelementptr inbounds double, double* %"J", i64 521
  store double              0x0, double* %".2506"
  %".2508" = getelementptr inbounds double, double* %"J", i64 522
  store double              0x0, double* %".2508"
  %".2510" = getelementptr inbounds double, double* %"J", i64 523
  store double              0x0, double* %".2510"
  %".2512" = getelementptr inbounds double, double* %"J", i64 525
  store double              0x0, double* %".2512"
  %".2514" = getelementptr inbounds double, double* %"J", i64 526
  store double              0x0, double* %".2514"
  %".2516" = getelementptr inbounds double, double* %"J", i64 527
  store double              0x0, double* %".2516"
  %".2518" = getelementptr inbounds double, double* %"J", i64 529
  store double              0x0, double* %".2518"
  %".2520" = getelementptr inbounds double, double* %"J", i64 530
  store double              0x0, double* %".2520"
  %".2522" = getelementptr inbounds double, double* %"J", i64 531
  store double              0x0, double* %".2522"
  %".2524" = getelementptr inbounds double, double* %"J", i64 532
  store double              0x0, double* %".2524"
  %".2526" = getelementptr inbounds double, double* %"J", i64 533
  store double              0x0, double* %".2526"
  %".2528" = getelementptr inbounds double, double* %"J", i64 534
  store double              0x0, double* %".2528"
  %".2530" = getelementptr inbounds double, double* %"J", i64 535
  store double              0x0, double* %".2530"
  %".2532" = getelementptr inbounds double, double* %"J", i64 536
  store double              0x0, double* %".2532"
  %".2534" = getelementptr inbounds double, double* %"J", i64 537
  store double              0x0, double* %".2534"
  %".2536" = getelementptr inbounds double, double* %"J", i64 538
  store double              0x0, double* %".2536"
  %".2538" = getelementptr inbounds double, double* %"J", i64 539
  store double              0x0, double* %".2538"
  %".2540" = getelementptr inbounds double, double* %"J", i64 541
  store double              0x0, double* %".2540"
  %".2542" = getelementptr inbounds double, double* %"J", i64 543
  store double              0x0, double* %".2542"
  %".2544" = getelementptr inbounds double, double* %"J", i64 544
  store double              0x0, double* %".2544"
  %".2546" = getelementptr inbounds double, double* %"J", i64 545
  store double              0x0, double* %".2546"
  %".2548" = getelementptr inbounds double, double* %"J", i64 547
  store double              0x0, double* %".2548"
  %".2550" = getelementptr inbounds double, double* %"J", i64 548
  store double              0x0, double* %".2550"
  %".2552" = getelementptr inbounds double, double* %"J", i64 549
  store double              0x0, double* %".2552"
  %".2554" = getelementptr inbounds double, double* %"J", i64 550
  store double              0x0, double* %".2554"
  %".2556" = getelementptr inbounds double, double* %"J", i64 551
  store double              0x0, double* %".2556"
  %".2558" = getelementptr inbounds double, double* %"J", i64 552
  store double              0x0, double* %".2558"
  %".2560" = getelementptr inbounds double, double* %"J", i64 553
  store double              0x0, double* %".2560"
  %".2562" = getelementptr inbounds double, double* %"J", i64 554
  store double              0x0, double* %".2562"
  %".2564" = getelementptr inbounds double, double* %"J", i64 555
  store double              0x0, double* %".2564"
  %".2566" = getelementptr inbounds double, double* %"J", i64 556
  store double              0x0, double* %".2566"
  %".2568" = getelementptr inbounds double, double* %"J", i64 557
  store double              0x0, double* %".2568"
  %".2570" = getelementptr inbounds double, double* %"J", i64 558
  store double              0x0, double* %".2570"
  %".2572" = getelementptr inbounds double, double* %"J", i64 561
  store double              0x0, double* %".2572"
  %".2574" = getelementptr inbounds double, double* %"J", i64 562
  store double              0x0, double* %".2574"
  %".2576" = getelementptr inbounds double, double* %"J", i64 563
  store double              0x0, double* %".2576"
  %".2578" = getelementptr inbounds double, double* %"J", i64 565
  store double              0x0, double* %".2578"
  %".2580" = getelementptr inbounds double, double* %"J", i64 566
  store double              0x0, double* %".2580"
  %".2582" = getelementptr inbounds double, double* %"J", i64 567
  store double              0x0, double* %".2582"
  %".2584" = getelementptr inbounds double, double* %"J", i64 568
  store double              0x0, double* %".2584"
  %".2586" = getelementptr inbounds double, double* %"J", i64 569
  store double              0x0, double* %".2586"
  %".2588" = getelementptr inbounds double, double* %"J", i64 570
  store double              0x0, double* %".2588"
  %".2590" = getelementptr inbounds double, double* %"J", i64 571
  store double              0x0, double* %".2590"
  %".2592" = getelementptr inbounds double, double* %"J", i64 572
  store double              0x0, double* %".2592"
  %".2594" = getelementptr inbounds double, double* %"J", i64 573
  store double              0x0, double* %".2594"
  %".2596" = getelementptr inbounds double, double* %"J", i64 574
  store double              0x0, double* %".2596"
  %".2598" = getelementptr inbounds double, double* %"J", i64 575
  store double              0x0, double* %".2598"
  %".2600" = getelementptr inbounds double, double* %"J", i64 576
  store double              0x0, double* %".2600"
  %".2602" = getelementptr inbounds double, double* %"J", i64 577
  store double              0x0, double* %".2602"
  %".2604" = getelementptr inbounds double, double* %"J", i64 579
  store double              0x0, double* %".2604"
  %".2606" = getelementptr inbounds double, double* %"J", i64 580
  store double              0x0, double* %".2606"
  %".2608" = getelementptr inbounds double, double* %"J", i64 581
  store double              0x0, double* %".2608"
  %".2610" = getelementptr inbounds double, double* %"J", i64 584
  store double              0x0, double* %".2610"
  %".2612" = getelementptr inbounds double, double* %"J", i64 585
  store double              0x0, double* %".2612"
  %".2614" = getelementptr inbounds double, double* %"J", i64 586
  store double              0x0, double* %".2614"
  %".2616" = getelementptr inbounds double, double* %"J", i64 587
  store double              0x0, double* %".2616"
  %".2618" = getelementptr inbounds double, double* %"J", i64 588
  store double              0x0, double* %".2618"
  %".2620" = getelementptr inbounds double, double* %"J", i64 589
  store double              0x0, double* %".2620"
  %".2622" = getelementptr inbounds double, double* %"J", i64 590
  store double              0x0, double* %".2622"
  %".2624" = getelementptr inbounds double, double* %"J", i64 591
  store double              0x0, double* %".2624"
  %".2626" = getelementptr inbounds double, double* %"J", i64 592
  store double              0x0, double* %".2626"
  %".2628" = getelementptr inbounds double, double* %"J", i64 593
  store double              0x0, double* %".2628"
  %".2630" = getelementptr inbounds double, double* %"J", i64 595
  store double              0x0, double* %".2630"
  %".2632" = getelementptr inbounds double, double* %"J", i64 597
  store double              0x0, double* %".2632"
  %".2634" = getelementptr inbounds double, double* %"J", i64 598
  store double              0x0, double* %".2634"
  %".2636" = getelementptr inbounds double, double* %"J", i64 599
  store double              0x0, double* %".2636"
  %".2638" = getelementptr inbounds double, double* %"J", i64 602
  store double              0x0, double* %".2638"
  %".2640" = getelementptr inbounds double, double* %"J", i64 603
  store double              0x0, double* %".2640"
  %".2642" = getelementptr inbounds double, double* %"J", i64 604
  store double              0x0, double* %".2642"
  %".2644" = getelementptr inbounds double, double* %"J", i64 605
  store double              0x0, double* %".2644"
  %".2646" = getelementptr inbounds double, double* %"J", i64 606
  store double              0x0, double* %".2646"
  %".2648" = getelementptr inbounds double, double* %"J", i64 607
  store double              0x0, double* %".2648"
  %".2650" = getelementptr inbounds double, double* %"J", i64 608
  store double              0x0, double* %".2650"
  %".2652" = getelementptr inbounds double, double* %"J", i64 609
  store double              0x0, double* %".2652"
  %".2654" = getelementptr inbounds double, double* %"J", i64 610
  store double              0x0, double* %".2654"
  %".2656" = getelementptr inbounds double, double* %"J", i64 611
  store double              0x0, double* %".2656"
  %".2658" = getelementptr inbounds double, double* %"J", i64 612
  store double              0x0, double* %".2658"
  %".2660" = getelementptr inbounds double, double* %"J", i64 615
  store double              0x0, double* %".2660"
  %".2662" = getelementptr inbounds double, double* %"J", i64 616
  store double              0x0, double* %".2662"
  %".2664" = getelementptr inbounds double, double* %"J", i64 617
  store double              0x0, double* %".2664"
  %".2666" = getelementptr inbounds double, double* %"J", i64 620
  store double              0x0, double* %".2666"
  %".2668" = getelementptr inbounds double, double* %"J", i64 621
  store double              0x0, double* %".2668"
  %".2670" = getelementptr inbounds double, double* %"J", i64 622
  store double              0x0, double* %".2670"
  %".2672" = getelementptr inbounds double, double* %"J", i64 623
  store double              0x0, double* %".2672"
  %".2674" = getelementptr inbounds double, double* %"J", i64 624
  store double              0x0, double* %".2674"
  %".2676" = getelementptr inbounds double, double* %"J", i64 625
  store double              0x0, double* %".2676"
  %".2678" = getelementptr inbounds double, double* %"J", i64 626
  store double              0x0, double* %".2678"
  %".2680" = getelementptr inbounds double, double* %"J", i64 627
  store double              0x0, double* %".2680"
  %".2682" = getelementptr inbounds double, double* %"J", i64 628
  store double              0x0, double* %".2682"
  %".2684" = getelementptr inbounds double, double* %"J", i64 629
  store double              0x0, double* %".2684"
  %".2686" = getelementptr inbounds double, double* %"J", i64 630
  store double              0x0, double* %".2686"
  %".2688" = getelementptr inbounds double, double* %"J", i64 631
  store double              0x0, double* %".2688"
  %".2690" = getelementptr inbounds double, double* %"J", i64 633
  store double              0x0, double* %".2690"
  %".2692" = getelementptr inbounds double, double* %"J", i64 634
  store double              0x0, double* %".2692"
  %".2694" = getelementptr inbounds double, double* %"J", i64 635
  store double              0x0, double* %".2694"
  %".2696" = getelementptr inbounds double, double* %"J", i64 639
  store double              0x0, double* %".2696"
  %".2698" = getelementptr inbounds double, double* %"J", i64 640
  store double              0x0, double* %".2698"
  %".2700" = getelementptr inbounds double, double* %"J", i64 641
  store double              0x0, double* %".2700"
  %".2702" = getelementptr inbounds double, double* %"J", i64 642
  store double              0x0, double* %".2702"
  %".2704" = getelementptr inbounds double, double* %"J", i64 643
  store double              0x0, double* %".2704"
  %".2706" = getelementptr inbounds double, double* %"J", i64 644
  store double              0x0, double* %".2706"
  %".2708" = getelementptr inbounds double, double* %"J", i64 645
  store double              0x0, double* %".2708"
  %".2710" = getelementptr inbounds double, double* %"J", i64 646
  store double              0x0, double* %".2710"
  %".2712" = getelementptr inbounds double, double* %"J", i64 647
  store double              0x0, double* %".2712"
  %".2714" = getelementptr inbounds double, double* %"J", i64 649
  store double              0x0, double* %".2714"
  %".2716" = getelementptr inbounds double, double* %"J", i64 651
  store double              0x0, double* %".2716"
  %".2718" = getelementptr inbounds double, double* %"J", i64 652
  store double              0x0, double* %".2718"
  %".2720" = getelementptr inbounds double, double* %"J", i64 653
  store double              0x0, double* %".2720"
  %".2722" = getelementptr inbounds double, double* %"J", i64 657
  store double              0x0, double* %".2722"
  %".2724" = getelementptr inbounds double, double* %"J", i64 658
  store double              0x0, double* %".2724"
  %".2726" = getelementptr inbounds double, double* %"J", i64 659
  store double              0x0, double* %".2726"
  %".2728" = getelementptr inbounds double, double* %"J", i64 660
  store double              0x0, double* %".2728"
  %".2730" = getelementptr inbounds double, double* %"J", i64 661
  store double              0x0, double* %".2730"
  %".2732" = getelementptr inbounds double, double* %"J", i64 662
  store double              0x0, double* %".2732"
  %".2734" = getelementptr inbounds double, double* %"J", i64 663
  store double              0x0, double* %".2734"
  %".2736" = getelementptr inbounds double, double* %"J", i64 664
  store double              0x0, double* %".2736"
  %".2738" = getelementptr inbounds double, double* %"J", i64 665
  store double              0x0, double* %".2738"
  %".2740" = getelementptr inbounds double, double* %"J", i64 666
  store double              0x0, double* %".2740"
  %".2742" = getelementptr inbounds double, double* %"J", i64 669
  store double              0x0, double* %".2742"
  %".2744" = getelementptr inbounds double, double* %"J", i64 670
  store double              0x0, double* %".2744"
  %".2746" = getelementptr inbounds double, double* %"J", i64 671
  store double              0x0, double* %".2746"
  %".2748" = getelementptr inbounds double, double* %"J", i64 675
  store double              0x0, double* %".2748"
  %".2750" = getelementptr inbounds double, double* %"J", i64 676
  store double              0x0, double* %".2750"
  %".2752" = getelementptr inbounds double, double* %"J", i64 677
  store double              0x0, double* %".2752"
  %".2754" = getelementptr inbounds double, double* %"J", i64 678
  store double              0x0, double* %".2754"
  %".2756" = getelementptr inbounds double, double* %"J", i64 679
  store double              0x0, double* %".2756"
  %".2758" = getelementptr inbounds double, double* %"J", i64 680
  store double              0x0, double* %".2758"
  %".2760" = getelementptr inbounds double, double* %"J", i64 681
  store double              0x0, double* %".2760"
  %".2762" = getelementptr inbounds double, double* %"J", i64 682
  store double              0x0, double* %".2762"
  %".2764" = getelementptr inbounds double, double* %"J", i64 683
  store double              0x0, double* %".2764"
  %".2766" = getelementptr inbounds double, double* %"J", i64 684
  store double              0x0, double* %".2766"
  %".2768" = getelementptr inbounds double, double* %"J", i64 685
  store double              0x0, double* %".2768"
  %".2770" = getelementptr inbounds double, double* %"J", i64 687
  store double              0x0, double* %".2770"
  %".2772" = getelementptr inbounds double, double* %"J", i64 688
  store double              0x0, double* %".2772"
  %".2774" = getelementptr inbounds double, double* %"J", i64 689
  store double              0x0, double* %".2774"
  %".2776" = getelementptr inbounds double, double* %"J", i64 693
  store double              0x0, double* %".2776"
  %".2778" = getelementptr inbounds double, double* %"J", i64 694
  store double              0x0, double* %".2778"
  %".2780" = getelementptr inbounds double, double* %"J", i64 695
  store double              0x0, double* %".2780"
  %".2782" = getelementptr inbounds double, double* %"J", i64 696
  store double              0x0, double* %".2782"
  %".2784" = getelementptr inbounds double, double* %"J", i64 697
  store double              0x0, double* %".2784"
  %".2786" = getelementptr inbounds double, double* %"J", i64 698
  store double              0x0, double* %".2786"
  %".2788" = getelementptr inbounds double, double* %"J", i64 699
  store double              0x0, double* %".2788"
  %".2790" = getelementptr inbounds double, double* %"J", i64 700
  store double              0x0, double* %".2790"
  %".2792" = getelementptr inbounds double, double* %"J", i64 701
  store double              0x0, double* %".2792"
  %".2794" = getelementptr inbounds double, double* %"J", i64 703
  store double              0x0, double* %".2794"
  %".2796" = getelementptr inbounds double, double* %"J", i64 705
  store double              0x0, double* %".2796"
  %".2798" = getelementptr inbounds double, double* %"J", i64 706
  store double              0x0, double* %".2798"
  %".2800" = getelementptr inbounds double, double* %"J", i64 707
  store double              0x0, double* %".2800"
  %".2802" = getelementptr inbounds double, double* %"J", i64 711
  store double              0x0, double* %".2802"
  %".2804" = getelementptr inbounds double, double* %"J", i64 712
  store double              0x0, double* %".2804"
  %".2806" = getelementptr inbounds double, double* %"J", i64 713
  store double              0x0, double* %".2806"
  %".2808" = getelementptr inbounds double, double* %"J", i64 714
  store double              0x0, double* %".2808"
  %".2810" = getelementptr inbounds double, double* %"J", i64 715
  store double              0x0, double* %".2810"
  %".2812" = getelementptr inbounds double, double* %"J", i64 716
  store double              0x0, double* %".2812"
  %".2814" = getelementptr inbounds double, double* %"J", i64 717
  store double              0x0, double* %".2814"
  %".2816" = getelementptr inbounds double, double* %"J", i64 718
  store double              0x0, double* %".2816"
  %".2818" = getelementptr inbounds double, double* %"J", i64 719
  store double              0x0, double* %".2818"
  %".2820" = getelementptr inbounds double, double* %"J", i64 720
  store double              0x0, double* %".2820"
  %".2822" = getelementptr inbounds double, double* %"J", i64 723
  store double              0x0, double* %".2822"
  %".2824" = getelementptr inbounds double, double* %"J", i64 724
  store double              0x0, double* %".2824"
  %".2826" = getelementptr inbounds double, double* %"J", i64 725
  store double              0x0, double* %".2826"
  %".2828" = getelementptr inbounds double, double* %"J", i64 729
  store double              0x0, double* %".2828"
  %".2830" = getelementptr inbounds double, double* %"J", i64 730
  store double              0x0, double* %".2830"
  %".2832" = getelementptr inbounds double, double* %"J", i64 731
  store double              0x0, double* %".2832"
  %".2834" = getelementptr inbounds double, double* %"J", i64 732
  store double              0x0, double* %".2834"
  %".2836" = getelementptr inbounds double, double* %"J", i64 733
  store double              0x0, double* %".2836"
  %".2838" = getelementptr inbounds double, double* %"J", i64 734
  store double              0x0, double* %".2838"
  %".2840" = getelementptr inbounds double, double* %"J", i64 735
  store double              0x0, double* %".2840"
  %".2842" = getelementptr inbounds double, double* %"J", i64 736
  store double              0x0, double* %".2842"
  %".2844" = getelementptr inbounds double, double* %"J", i64 737
  store double              0x0, double* %".2844"
  %".2846" = getelementptr inbounds double, double* %"J", i64 738
  store double              0x0, double* %".2846"
  %".2848" = getelementptr inbounds double, double* %"J", i64 739
  store double              0x0, double* %".2848"
  %".2850" = getelementptr inbounds double, double* %"J", i64 741
  store double              0x0, double* %".2850"
  %".2852" = getelementptr inbounds double, double* %"J", i64 742
  store double              0x0, double* %".2852"
  %".2854" = getelementptr inbounds double, double* %"J", i64 743
  store double              0x0, double* %".2854"
  %".2856" = getelementptr inbounds double, double* %"J", i64 747
  store double              0x0, double* %".2856"
  %".2858" = getelementptr inbounds double, double* %"J", i64 748
  store double              0x0, double* %".2858"
  %".2860" = getelementptr inbounds double, double* %"J", i64 749
  store double              0x0, double* %".2860"
  %".2862" = getelementptr inbounds double, double* %"J", i64 750
  store double              0x0, double* %".2862"
  %".2864" = getelementptr inbounds double, double* %"J", i64 751
  store double              0x0, double* %".2864"
  %".2866" = getelementptr inbounds double, double* %"J", i64 752
  store double              0x0, double* %".2866"
  %".2868" = getelementptr inbounds double, double* %"J", i64 753
  store double              0x0, double* %".2868"
  %".2870" = getelementptr inbounds double, double* %"J", i64 754
  store double              0x0, double* %".2870"
  %".2872" = getelementptr inbounds double, double* %"J", i64 755
  store double              0x0, double* %".2872"
  %".2874" = getelementptr inbounds double, double* %"J", i64 757
  store double              0x0, double* %".2874"
  %".2876" = getelementptr inbounds double, double* %"J", i64 759
  store double              0x0, double* %".2876"
  %".2878" = getelementptr inbounds double, double* %"J", i64 760
  store double              0x0, double* %".2878"
  %".2880" = getelementptr inbounds double, double* %"J", i64 761
  store double              0x0, double* %".2880"
  %".2882" = getelementptr inbounds double, double* %"J", i64 765
  store double              0x0, double* %".2882"
  %".2884" = getelementptr inbounds double, double* %"J", i64 766
  store double              0x0, double* %".2884"
  %".2886" = getelementptr inbounds double, double* %"J", i64 767
  store double              0x0, double* %".2886"
  %".2888" = getelementptr inbounds double, double* %"J", i64 768
  store double              0x0, double* %".2888"
  %".2890" = getelementptr inbounds double, double* %"J", i64 769
  store double              0x0, double* %".2890"
  %".2892" = getelementptr inbounds double, double* %"J", i64 770
  store double              0x0, double* %".2892"
  %".2894" = getelementptr inbounds double, double* %"J", i64 771
  store double              0x0, double* %".2894"
  %".2896" = getelementptr inbounds double, double* %"J", i64 772
  store double              0x0, double* %".2896"
  %".2898" = getelementptr inbounds double, double* %"J", i64 773
  store double              0x0, double* %".2898"
  %".2900" = getelementptr inbounds double, double* %"J", i64 774
  store double              0x0, double* %".2900"
  %".2902" = getelementptr inbounds double, double* %"J", i64 777
  store double              0x0, double* %".2902"
  %".2904" = getelementptr inbounds double, double* %"J", i64 778
  store double              0x0, double* %".2904"
  %".2906" = getelementptr inbounds double, double* %"J", i64 779
  store double              0x0, double* %".2906"
  %".2908" = getelementptr inbounds double, double* %"J", i64 783
  store double              0x0, double* %".2908"
  %".2910" = getelementptr inbounds double, double* %"J", i64 784
  store double              0x0, double* %".2910"
  %".2912" = getelementptr inbounds double, double* %"J", i64 785
  store double              0x0, double* %".2912"
  %".2914" = getelementptr inbounds double, double* %"J", i64 786
  store double              0x0, double* %".2914"
  %".2916" = getelementptr inbounds double, double* %"J", i64 787
  store double              0x0, double* %".2916"
  %".2918" = getelementptr inbounds double, double* %"J", i64 788
  store double              0x0, double* %".2918"
  %".2920" = getelementptr inbounds double, double* %"J", i64 789
  store double              0x0, double* %".2920"
  %".2922" = getelementptr inbounds double, double* %"J", i64 790
  store double              0x0, double* %".2922"
  %".2924" = getelementptr inbounds double, double* %"J", i64 791
  store double              0x0, double* %".2924"
  %".2926" = getelementptr inbounds double, double* %"J", i64 792
  store double              0x0, double* %".2926"
  %".2928" = getelementptr inbounds double, double* %"J", i64 793
  store double              0x0, double* %".2928"
  %".2930" = getelementptr inbounds double, double* %"J", i64 795
  store double              0x0, double* %".2930"
  %".2932" = getelementptr inbounds double, double* %"J", i64 796
  store double              0x0, double* %".2932"
  %".2934" = getelementptr inbounds double, double* %"J", i64 797
  store double              0x0, double* %".2934"
  %".2936" = getelementptr inbounds double, double* %"J", i64 801
  store double              0x0, double* %".2936"
  %".2938" = getelementptr inbounds double, double* %"J", i64 802
  store double              0x0, double* %".2938"
  %".2940" = getelementptr inbounds double, double* %"J", i64 803
  store double              0x0, double* %".2940"
  %".2942" = getelementptr inbounds double, double* %"J", i64 804
  store double              0x0, double* %".2942"
  %".2944" = getelementptr inbounds double, double* %"J", i64 805
  store double              0x0, double* %".2944"
  %".2946" = getelementptr inbounds double, double* %"J", i64 806
  store double              0x0, double* %".2946"
  %".2948" = getelementptr inbounds double, double* %"J", i64 807
  store double              0x0, double* %".2948"
  %".2950" = getelementptr inbounds double, double* %"J", i64 808
  store double              0x0, double* %".2950"
  %".2952" = getelementptr inbounds double, double* %"J", i64 809
  store double              0x0, double* %".2952"
  ret void
}

declare double @"llvm.cos.f64"(double %".1")

declare double @"llvm.sin.f64"(double %".1")
