; ModuleID = "mbs_coman_groundwalker_sensors_23533b126988a966"
target triple = "unknown-unknown-unknown"
target datalayout = ""

define void @"mbs_coman_groundwalker_sensors_23533b126988a966"(double* noalias %"q", double* noalias %"qd", double* noalias %"params", double* noalias %"P", double* noalias %"R", double* noalias %"V", double* noalias %"OM", double* noalias %"J", double* noalias %"JdQd") noinline nounwind
{
entry:
  %".11" = bitcast double* %"J" to i8*
  call void @"llvm.memset.p0i8.i64"(i8* %".11", i8 0, i64 10800, i1 0)
  %".13" = getelementptr inbounds double, double* %"q", i64 2
  %".14" = load double, double* %".13"
  %"C_FB_R2" = call double @"llvm.cos.f64"(double %".14")
  %".16" = getelementptr inbounds double, double* %"q", i64 3
  %".17" = load double, double* %".16"
  %"C_RHipSag" = call double @"llvm.cos.f64"(double %".17")
  %".19" = fmul double %"C_FB_R2", %"C_RHipSag"
  %".20" = getelementptr inbounds double, double* %"q", i64 2
  %".21" = load double, double* %".20"
  %"S_FB_R2" = call double @"llvm.sin.f64"(double %".21")
  %".23" = getelementptr inbounds double, double* %"q", i64 3
  %".24" = load double, double* %".23"
  %"S_RHipSag" = call double @"llvm.sin.f64"(double %".24")
  %".26" = fmul double %"S_FB_R2", %"S_RHipSag"
  %"W_RHipSag_00" = fsub double %".19", %".26"
  %".28" = fmul double %"C_FB_R2", %"S_RHipSag"
  %".29" = fmul double %"C_RHipSag", %"S_FB_R2"
  %"W_RHipSag_02" = fadd double %".28", %".29"
  %".31" = getelementptr inbounds double, double* %"q", i64 4
  %".32" = load double, double* %".31"
  %"C_RKneeSag" = call double @"llvm.cos.f64"(double %".32")
  %".34" = fmul double %"C_RKneeSag", %"W_RHipSag_00"
  %".35" = getelementptr inbounds double, double* %"q", i64 4
  %".36" = load double, double* %".35"
  %"S_RKneeSag" = call double @"llvm.sin.f64"(double %".36")
  %".38" = fmul double %"S_RKneeSag", %"W_RHipSag_02"
  %"W_RKneeSag_00" = fsub double %".34", %".38"
  %".40" = fmul double %"C_RKneeSag", %"W_RHipSag_02"
  %".41" = fmul double %"S_RKneeSag", %"W_RHipSag_00"
  %"W_RKneeSag_02" = fadd double %".40", %".41"
  %".43" = getelementptr inbounds double, double* %"q", i64 5
  %".44" = load double, double* %".43"
  %"C_RAnkSag" = call double @"llvm.cos.f64"(double %".44")
  %".46" = fmul double %"C_RAnkSag", %"W_RKneeSag_00"
  %".47" = getelementptr inbounds double, double* %"q", i64 5
  %".48" = load double, double* %".47"
  %"S_RAnkSag" = call double @"llvm.sin.f64"(double %".48")
  %".50" = fmul double %"S_RAnkSag", %"W_RKneeSag_02"
  %"W_RAnkSag_00" = fsub double %".46", %".50"
  %".52" = fmul double %"C_RAnkSag", %"W_RKneeSag_02"
  %".53" = fmul double %"S_RAnkSag", %"W_RKneeSag_00"
  %"W_RAnkSag_02" = fadd double %".52", %".53"
  %".55" = getelementptr inbounds double, double* %"q", i64 0
  %"q_FB_T1" = load double, double* %".55"
  %".57" = getelementptr inbounds double, double* %"params", i64 54
  %"d_RLowLeg_z" = load double, double* %".57"
  %".59" = getelementptr inbounds double, double* %"params", i64 41
  %"d_RThighLowLeg_z" = load double, double* %".59"
  %".61" = fadd double %"d_RLowLeg_z", %"d_RThighLowLeg_z"
  %".62" = fmul double %"W_RHipSag_02", %".61"
  %"P_RKneeSag_x" = fadd double %"q_FB_T1", %".62"
  %".64" = getelementptr inbounds double, double* %"params", i64 67
  %"d_RFootmot_z" = load double, double* %".64"
  %".66" = fmul double %"W_RKneeSag_02", %"d_RFootmot_z"
  %"P_RAnkSag_x" = fadd double %"P_RKneeSag_x", %".66"
  %".68" = getelementptr inbounds double, double* %"params", i64 351
  %"dpt_r_heel_x" = load double, double* %".68"
  %".70" = fmul double %"W_RAnkSag_00", %"dpt_r_heel_x"
  %".71" = fadd double %"P_RAnkSag_x", %".70"
  %".72" = getelementptr inbounds double, double* %"params", i64 353
  %"dpt_r_heel_z" = load double, double* %".72"
  %".74" = fmul double %"W_RAnkSag_02", %"dpt_r_heel_z"
  %"PT_r_heel_x" = fadd double %".71", %".74"
  %".76" = getelementptr inbounds double, double* %"params", i64 14
  %"d_RHipMot_y" = load double, double* %".76"
  %".78" = getelementptr inbounds double, double* %"params", i64 27
  %"d_RThighUpLeg_y" = load double, double* %".78"
  %"P_RKneeSag_y" = fadd double %"d_RHipMot_y", %"d_RThighUpLeg_y"
  %".81" = fsub double 0x8000000000000000, %"C_FB_R2"
  %".82" = fmul double %".81", %"S_RHipSag"
  %".83" = fmul double %"C_RHipSag", %"S_FB_R2"
  %"W_RHipSag_20" = fsub double %".82", %".83"
  %".85" = fmul double %"C_FB_R2", %"C_RHipSag"
  %".86" = fmul double %"S_FB_R2", %"S_RHipSag"
  %"W_RHipSag_22" = fsub double %".85", %".86"
  %".88" = fmul double %"C_RKneeSag", %"W_RHipSag_20"
  %".89" = fmul double %"S_RKneeSag", %"W_RHipSag_22"
  %"W_RKneeSag_20" = fsub double %".88", %".89"
  %".91" = fmul double %"C_RKneeSag", %"W_RHipSag_22"
  %".92" = fmul double %"S_RKneeSag", %"W_RHipSag_20"
  %"W_RKneeSag_22" = fadd double %".91", %".92"
  %".94" = fmul double %"C_RAnkSag", %"W_RKneeSag_20"
  %".95" = fmul double %"S_RAnkSag", %"W_RKneeSag_22"
  %"W_RAnkSag_20" = fsub double %".94", %".95"
  %".97" = fmul double %"C_RAnkSag", %"W_RKneeSag_22"
  %".98" = fmul double %"S_RAnkSag", %"W_RKneeSag_20"
  %"W_RAnkSag_22" = fadd double %".97", %".98"
  %".100" = getelementptr inbounds double, double* %"q", i64 1
  %"q_FB_T3" = load double, double* %".100"
  %".102" = fadd double %"d_RLowLeg_z", %"d_RThighLowLeg_z"
  %".103" = fmul double %"W_RHipSag_22", %".102"
  %"P_RKneeSag_z" = fadd double %"q_FB_T3", %".103"
  %".105" = fmul double %"W_RKneeSag_22", %"d_RFootmot_z"
  %"P_RAnkSag_z" = fadd double %"P_RKneeSag_z", %".105"
  %".107" = fmul double %"W_RAnkSag_20", %"dpt_r_heel_x"
  %".108" = fadd double %"P_RAnkSag_z", %".107"
  %".109" = fmul double %"W_RAnkSag_22", %"dpt_r_heel_z"
  %"PT_r_heel_z" = fadd double %".108", %".109"
  %".111" = getelementptr inbounds double, double* %"qd", i64 2
  %"qd_FB_R2" = load double, double* %".111"
  %".113" = getelementptr inbounds double, double* %"qd", i64 3
  %"qd_RHipSag" = load double, double* %".113"
  %"OM_RHipSag_y" = fadd double %"qd_FB_R2", %"qd_RHipSag"
  %".116" = getelementptr inbounds double, double* %"qd", i64 4
  %"qd_RKneeSag" = load double, double* %".116"
  %"OM_RKneeSag_y" = fadd double %"OM_RHipSag_y", %"qd_RKneeSag"
  %".119" = getelementptr inbounds double, double* %"qd", i64 0
  %"qd_FB_T1" = load double, double* %".119"
  %".121" = fmul double %"C_FB_R2", %"qd_FB_T1"
  %".122" = getelementptr inbounds double, double* %"qd", i64 1
  %"qd_FB_T3" = load double, double* %".122"
  %".124" = fmul double %"S_FB_R2", %"qd_FB_T3"
  %"V_FB_R2_x" = fsub double %".121", %".124"
  %".126" = fmul double %"C_FB_R2", %"qd_FB_T3"
  %".127" = fmul double %"S_FB_R2", %"qd_FB_T1"
  %"V_FB_R2_z" = fadd double %".126", %".127"
  %".129" = fmul double %"C_RHipSag", %"V_FB_R2_x"
  %".130" = fmul double %"S_RHipSag", %"V_FB_R2_z"
  %"V_RHipSag_x" = fsub double %".129", %".130"
  %".132" = fmul double %"C_RHipSag", %"V_FB_R2_z"
  %".133" = fmul double %"S_RHipSag", %"V_FB_R2_x"
  %"V_RHipSag_z" = fadd double %".132", %".133"
  %".135" = fadd double %"d_RLowLeg_z", %"d_RThighLowLeg_z"
  %".136" = fmul double %"OM_RHipSag_y", %".135"
  %".137" = fadd double %"V_RHipSag_x", %".136"
  %".138" = fmul double %"C_RKneeSag", %".137"
  %".139" = fmul double %"S_RKneeSag", %"V_RHipSag_z"
  %"V_RKneeSag_x" = fsub double %".138", %".139"
  %".141" = fmul double %"C_RKneeSag", %"V_RHipSag_z"
  %".142" = fadd double %"d_RLowLeg_z", %"d_RThighLowLeg_z"
  %".143" = fmul double %"OM_RHipSag_y", %".142"
  %".144" = fadd double %"V_RHipSag_x", %".143"
  %".145" = fmul double %"S_RKneeSag", %".144"
  %"V_RKneeSag_z" = fadd double %".141", %".145"
  %".147" = fmul double %"OM_RKneeSag_y", %"d_RFootmot_z"
  %".148" = fadd double %"V_RKneeSag_x", %".147"
  %".149" = fmul double %"C_RAnkSag", %".148"
  %".150" = fmul double %"S_RAnkSag", %"V_RKneeSag_z"
  %"V_RAnkSag_x" = fsub double %".149", %".150"
  %".152" = fmul double %"C_RAnkSag", %"V_RKneeSag_z"
  %".153" = fmul double %"OM_RKneeSag_y", %"d_RFootmot_z"
  %".154" = fadd double %"V_RKneeSag_x", %".153"
  %".155" = fmul double %"S_RAnkSag", %".154"
  %"V_RAnkSag_z" = fadd double %".152", %".155"
  %".157" = getelementptr inbounds double, double* %"qd", i64 5
  %"qd_RAnkSag" = load double, double* %".157"
  %"OM_RAnkSag_y" = fadd double %"OM_RKneeSag_y", %"qd_RAnkSag"
  %"WD_r_heel_x" = fmul double %"OM_RAnkSag_y", %"dpt_r_heel_z"
  %".161" = fsub double 0x8000000000000000, %"OM_RAnkSag_y"
  %"WD_r_heel_z" = fmul double %".161", %"dpt_r_heel_x"
  %".163" = fadd double %"V_RAnkSag_x", %"WD_r_heel_x"
  %".164" = fmul double %"W_RAnkSag_00", %".163"
  %".165" = fadd double %"V_RAnkSag_z", %"WD_r_heel_z"
  %".166" = fmul double %"W_RAnkSag_02", %".165"
  %"V_0" = fadd double %".164", %".166"
  %".168" = fadd double %"V_RAnkSag_x", %"WD_r_heel_x"
  %".169" = fmul double %"W_RAnkSag_20", %".168"
  %".170" = fadd double %"V_RAnkSag_z", %"WD_r_heel_z"
  %".171" = fmul double %"W_RAnkSag_22", %".170"
  %"V_2" = fadd double %".169", %".171"
  %".173" = fadd double %"d_RLowLeg_z", %"d_RThighLowLeg_z"
  %"WR_RKneeSag_x" = fmul double %"OM_RHipSag_y", %".173"
  %".175" = fmul double %"OM_RHipSag_y", %"S_RKneeSag"
  %"Ap_RKneeSag_x" = fmul double %".175", %"WR_RKneeSag_x"
  %".177" = fsub double 0x8000000000000000, %"C_RKneeSag"
  %".178" = fmul double %".177", %"OM_RHipSag_y"
  %"Ap_RKneeSag_z" = fmul double %".178", %"WR_RKneeSag_x"
  %"WR_RAnkSag_x" = fmul double %"OM_RKneeSag_y", %"d_RFootmot_z"
  %".181" = fmul double %"Ap_RKneeSag_x", %"C_RAnkSag"
  %".182" = fmul double %"OM_RKneeSag_y", %"WR_RAnkSag_x"
  %".183" = fsub double %"Ap_RKneeSag_z", %".182"
  %".184" = fmul double %"S_RAnkSag", %".183"
  %"Ap_RAnkSag_x" = fsub double %".181", %".184"
  %".186" = fmul double %"Ap_RKneeSag_x", %"S_RAnkSag"
  %".187" = fmul double %"OM_RKneeSag_y", %"WR_RAnkSag_x"
  %".188" = fsub double %"Ap_RKneeSag_z", %".187"
  %".189" = fmul double %"C_RAnkSag", %".188"
  %"Ap_RAnkSag_z" = fadd double %".186", %".189"
  %".191" = fmul double %"OM_RAnkSag_y", %"WD_r_heel_z"
  %".192" = fadd double %"Ap_RAnkSag_x", %".191"
  %".193" = fmul double %"W_RAnkSag_00", %".192"
  %".194" = fmul double %"OM_RAnkSag_y", %"WD_r_heel_x"
  %".195" = fsub double %"Ap_RAnkSag_z", %".194"
  %".196" = fmul double %"W_RAnkSag_02", %".195"
  %"JdQd_0" = fadd double %".193", %".196"
  %".198" = fmul double %"OM_RAnkSag_y", %"WD_r_heel_z"
  %".199" = fadd double %"Ap_RAnkSag_x", %".198"
  %".200" = fmul double %"W_RAnkSag_20", %".199"
  %".201" = fmul double %"OM_RAnkSag_y", %"WD_r_heel_x"
  %".202" = fsub double %"Ap_RAnkSag_z", %".201"
  %".203" = fmul double %"W_RAnkSag_22", %".202"
  %"JdQd_2" = fadd double %".200", %".203"
  %"J_0_0_2" = fsub double %"PT_r_heel_z", %"q_FB_T3"
  %"J_0_2_2" = fsub double %"q_FB_T1", %"PT_r_heel_x"
  %"J_0_0_3" = fsub double %"PT_r_heel_z", %"q_FB_T3"
  %"J_0_2_3" = fsub double %"q_FB_T1", %"PT_r_heel_x"
  %"J_0_0_4" = fsub double %"PT_r_heel_z", %"P_RKneeSag_z"
  %"J_0_2_4" = fsub double %"P_RKneeSag_x", %"PT_r_heel_x"
  %"J_0_0_5" = fsub double %"PT_r_heel_z", %"P_RAnkSag_z"
  %"J_0_2_5" = fsub double %"P_RAnkSag_x", %"PT_r_heel_x"
  %".213" = getelementptr inbounds double, double* %"params", i64 354
  %"dpt_r_ball_x" = load double, double* %".213"
  %".215" = fmul double %"W_RAnkSag_00", %"dpt_r_ball_x"
  %".216" = fadd double %"P_RAnkSag_x", %".215"
  %".217" = getelementptr inbounds double, double* %"params", i64 356
  %"dpt_r_ball_z" = load double, double* %".217"
  %".219" = fmul double %"W_RAnkSag_02", %"dpt_r_ball_z"
  %"PT_r_ball_x" = fadd double %".216", %".219"
  %".221" = fmul double %"W_RAnkSag_20", %"dpt_r_ball_x"
  %".222" = fadd double %"P_RAnkSag_z", %".221"
  %".223" = fmul double %"W_RAnkSag_22", %"dpt_r_ball_z"
  %"PT_r_ball_z" = fadd double %".222", %".223"
  %"WD_r_ball_x" = fmul double %"OM_RAnkSag_y", %"dpt_r_ball_z"
  %".226" = fsub double 0x8000000000000000, %"OM_RAnkSag_y"
  %"WD_r_ball_z" = fmul double %".226", %"dpt_r_ball_x"
  %".228" = fadd double %"V_RAnkSag_x", %"WD_r_ball_x"
  %".229" = fmul double %"W_RAnkSag_00", %".228"
  %".230" = fadd double %"V_RAnkSag_z", %"WD_r_ball_z"
  %".231" = fmul double %"W_RAnkSag_02", %".230"
  %"V_0_2" = fadd double %".229", %".231"
  %".233" = fadd double %"V_RAnkSag_x", %"WD_r_ball_x"
  %".234" = fmul double %"W_RAnkSag_20", %".233"
  %".235" = fadd double %"V_RAnkSag_z", %"WD_r_ball_z"
  %".236" = fmul double %"W_RAnkSag_22", %".235"
  %"V_2_2" = fadd double %".234", %".236"
  %".238" = fmul double %"OM_RAnkSag_y", %"WD_r_ball_z"
  %".239" = fadd double %"Ap_RAnkSag_x", %".238"
  %".240" = fmul double %"W_RAnkSag_00", %".239"
  %".241" = fmul double %"OM_RAnkSag_y", %"WD_r_ball_x"
  %".242" = fsub double %"Ap_RAnkSag_z", %".241"
  %".243" = fmul double %"W_RAnkSag_02", %".242"
  %"JdQd_0_2" = fadd double %".240", %".243"
  %".245" = fmul double %"OM_RAnkSag_y", %"WD_r_ball_z"
  %".246" = fadd double %"Ap_RAnkSag_x", %".245"
  %".247" = fmul double %"W_RAnkSag_20", %".246"
  %".248" = fmul double %"OM_RAnkSag_y", %"WD_r_ball_x"
  %".249" = fsub double %"Ap_RAnkSag_z", %".248"
  %".250" = fmul double %"W_RAnkSag_22", %".249"
  %"JdQd_2_2" = fadd double %".247", %".250"
  %"J_1_0_2" = fsub double %"PT_r_ball_z", %"q_FB_T3"
  %"J_1_2_2" = fsub double %"q_FB_T1", %"PT_r_ball_x"
  %"J_1_0_3" = fsub double %"PT_r_ball_z", %"q_FB_T3"
  %"J_1_2_3" = fsub double %"q_FB_T1", %"PT_r_ball_x"
  %"J_1_0_4" = fsub double %"PT_r_ball_z", %"P_RKneeSag_z"
  %"J_1_2_4" = fsub double %"P_RKneeSag_x", %"PT_r_ball_x"
  %"J_1_0_5" = fsub double %"PT_r_ball_z", %"P_RAnkSag_z"
  %"J_1_2_5" = fsub double %"P_RAnkSag_x", %"PT_r_ball_x"
  %".260" = getelementptr inbounds double, double* %"params", i64 357
  %"dpt_r_sole_front_left_x" = load double, double* %".260"
  %".262" = fmul double %"W_RAnkSag_00", %"dpt_r_sole_front_left_x"
  %".263" = fadd double %"P_RAnkSag_x", %".262"
  %".264" = getelementptr inbounds double, double* %"params", i64 359
  %"dpt_r_sole_front_left_z" = load double, double* %".264"
  %".266" = fmul double %"W_RAnkSag_02", %"dpt_r_sole_front_left_z"
  %"PT_r_sole_front_left_x" = fadd double %".263", %".266"
  %".268" = getelementptr inbounds double, double* %"params", i64 358
  %"dpt_r_sole_front_left_y" = load double, double* %".268"
  %"PT_r_sole_front_left_y" = fadd double %"P_RKneeSag_y", %"dpt_r_sole_front_left_y"
  %".271" = fmul double %"W_RAnkSag_20", %"dpt_r_sole_front_left_x"
  %".272" = fadd double %"P_RAnkSag_z", %".271"
  %".273" = fmul double %"W_RAnkSag_22", %"dpt_r_sole_front_left_z"
  %"PT_r_sole_front_left_z" = fadd double %".272", %".273"
  %"WD_r_sole_front_left_x" = fmul double %"OM_RAnkSag_y", %"dpt_r_sole_front_left_z"
  %".276" = fsub double 0x8000000000000000, %"OM_RAnkSag_y"
  %"WD_r_sole_front_left_z" = fmul double %".276", %"dpt_r_sole_front_left_x"
  %".278" = fadd double %"V_RAnkSag_x", %"WD_r_sole_front_left_x"
  %".279" = fmul double %"W_RAnkSag_00", %".278"
  %".280" = fadd double %"V_RAnkSag_z", %"WD_r_sole_front_left_z"
  %".281" = fmul double %"W_RAnkSag_02", %".280"
  %"V_0_3" = fadd double %".279", %".281"
  %".283" = fadd double %"V_RAnkSag_x", %"WD_r_sole_front_left_x"
  %".284" = fmul double %"W_RAnkSag_20", %".283"
  %".285" = fadd double %"V_RAnkSag_z", %"WD_r_sole_front_left_z"
  %".286" = fmul double %"W_RAnkSag_22", %".285"
  %"V_2_3" = fadd double %".284", %".286"
  %".288" = fmul double %"OM_RAnkSag_y", %"WD_r_sole_front_left_z"
  %".289" = fadd double %"Ap_RAnkSag_x", %".288"
  %".290" = fmul double %"W_RAnkSag_00", %".289"
  %".291" = fmul double %"OM_RAnkSag_y", %"WD_r_sole_front_left_x"
  %".292" = fsub double %"Ap_RAnkSag_z", %".291"
  %".293" = fmul double %"W_RAnkSag_02", %".292"
  %"JdQd_0_3" = fadd double %".290", %".293"
  %".295" = fmul double %"OM_RAnkSag_y", %"WD_r_sole_front_left_z"
  %".296" = fadd double %"Ap_RAnkSag_x", %".295"
  %".297" = fmul double %"W_RAnkSag_20", %".296"
  %".298" = fmul double %"OM_RAnkSag_y", %"WD_r_sole_front_left_x"
  %".299" = fsub double %"Ap_RAnkSag_z", %".298"
  %".300" = fmul double %"W_RAnkSag_22", %".299"
  %"JdQd_2_3" = fadd double %".297", %".300"
  %"J_2_0_2" = fsub double %"PT_r_sole_front_left_z", %"q_FB_T3"
  %"J_2_2_2" = fsub double %"q_FB_T1", %"PT_r_sole_front_left_x"
  %"J_2_0_3" = fsub double %"PT_r_sole_front_left_z", %"q_FB_T3"
  %"J_2_2_3" = fsub double %"q_FB_T1", %"PT_r_sole_front_left_x"
  %"J_2_0_4" = fsub double %"PT_r_sole_front_left_z", %"P_RKneeSag_z"
  %"J_2_2_4" = fsub double %"P_RKneeSag_x", %"PT_r_sole_front_left_x"
  %"J_2_0_5" = fsub double %"PT_r_sole_front_left_z", %"P_RAnkSag_z"
  %"J_2_2_5" = fsub double %"P_RAnkSag_x", %"PT_r_sole_front_left_x"
  %".310" = getelementptr inbounds double, double* %"params", i64 360
  %"dpt_r_sole_front_right_x" = load double, double* %".310"
  %".312" = fmul double %"W_RAnkSag_00", %"dpt_r_sole_front_right_x"
  %".313" = fadd double %"P_RAnkSag_x", %".312"
  %".314" = getelementptr inbounds double, double* %"params", i64 362
  %"dpt_r_sole_front_right_z" = load double, double* %".314"
  %".316" = fmul double %"W_RAnkSag_02", %"dpt_r_sole_front_right_z"
  %"PT_r_sole_front_right_x" = fadd double %".313", %".316"
  %".318" = getelementptr inbounds double, double* %"params", i64 361
  %"dpt_r_sole_front_right_y" = load double, double* %".318"
  %"PT_r_sole_front_right_y" = fadd double %"P_RKneeSag_y", %"dpt_r_sole_front_right_y"
  %".321" = fmul double %"W_RAnkSag_20", %"dpt_r_sole_front_right_x"
  %".322" = fadd double %"P_RAnkSag_z", %".321"
  %".323" = fmul double %"W_RAnkSag_22", %"dpt_r_sole_front_right_z"
  %"PT_r_sole_front_right_z" = fadd double %".322", %".323"
  %"WD_r_sole_front_right_x" = fmul double %"OM_RAnkSag_y", %"dpt_r_sole_front_right_z"
  %".326" = fsub double 0x8000000000000000, %"OM_RAnkSag_y"
  %"WD_r_sole_front_right_z" = fmul double %".326", %"dpt_r_sole_front_right_x"
  %".328" = fadd double %"V_RAnkSag_x", %"WD_r_sole_front_right_x"
  %".329" = fmul double %"W_RAnkSag_00", %".328"
  %".330" = fadd double %"V_RAnkSag_z", %"WD_r_sole_front_right_z"
  %".331" = fmul double %"W_RAnkSag_02", %".330"
  %"V_0_4" = fadd double %".329", %".331"
  %".333" = fadd double %"V_RAnkSag_x", %"WD_r_sole_front_right_x"
  %".334" = fmul double %"W_RAnkSag_20", %".333"
  %".335" = fadd double %"V_RAnkSag_z", %"WD_r_sole_front_right_z"
  %".336" = fmul double %"W_RAnkSag_22", %".335"
  %"V_2_4" = fadd double %".334", %".336"
  %".338" = fmul double %"OM_RAnkSag_y", %"WD_r_sole_front_right_z"
  %".339" = fadd double %"Ap_RAnkSag_x", %".338"
  %".340" = fmul double %"W_RAnkSag_00", %".339"
  %".341" = fmul double %"OM_RAnkSag_y", %"WD_r_sole_front_right_x"
  %".342" = fsub double %"Ap_RAnkSag_z", %".341"
  %".343" = fmul double %"W_RAnkSag_02", %".342"
  %"JdQd_0_4" = fadd double %".340", %".343"
  %".345" = fmul double %"OM_RAnkSag_y", %"WD_r_sole_front_right_z"
  %".346" = fadd double %"Ap_RAnkSag_x", %".345"
  %".347" = fmul double %"W_RAnkSag_20", %".346"
  %".348" = fmul double %"OM_RAnkSag_y", %"WD_r_sole_front_right_x"
  %".349" = fsub double %"Ap_RAnkSag_z", %".348"
  %".350" = fmul double %"W_RAnkSag_22", %".349"
  %"JdQd_2_4" = fadd double %".347", %".350"
  %"J_3_0_2" = fsub double %"PT_r_sole_front_right_z", %"q_FB_T3"
  %"J_3_2_2" = fsub double %"q_FB_T1", %"PT_r_sole_front_right_x"
  %"J_3_0_3" = fsub double %"PT_r_sole_front_right_z", %"q_FB_T3"
  %"J_3_2_3" = fsub double %"q_FB_T1", %"PT_r_sole_front_right_x"
  %"J_3_0_4" = fsub double %"PT_r_sole_front_right_z", %"P_RKneeSag_z"
  %"J_3_2_4" = fsub double %"P_RKneeSag_x", %"PT_r_sole_front_right_x"
  %"J_3_0_5" = fsub double %"PT_r_sole_front_right_z", %"P_RAnkSag_z"
  %"J_3_2_5" = fsub double %"P_RAnkSag_x", %"PT_r_sole_front_right_x"
  %".360" = getelementptr inbounds double, double* %"params", i64 363
  %"dpt_r_sole_back_left_x" = load double, double* %".360"
  %".362" = fmul double %"W_RAnkSag_00", %"dpt_r_sole_back_left_x"
  %".363" = fadd double %"P_RAnkSag_x", %".362"
  %".364" = getelementptr inbounds double, double* %"params", i64 365
  %"dpt_r_sole_back_left_z" = load double, double* %".364"
  %".366" = fmul double %"W_RAnkSag_02", %"dpt_r_sole_back_left_z"
  %"PT_r_sole_back_left_x" = fadd double %".363", %".366"
  %".368" = getelementptr inbounds double, double* %"params", i64 364
  %"dpt_r_sole_back_left_y" = load double, double* %".368"
  %"PT_r_sole_back_left_y" = fadd double %"P_RKneeSag_y", %"dpt_r_sole_back_left_y"
  %".371" = fmul double %"W_RAnkSag_20", %"dpt_r_sole_back_left_x"
  %".372" = fadd double %"P_RAnkSag_z", %".371"
  %".373" = fmul double %"W_RAnkSag_22", %"dpt_r_sole_back_left_z"
  %"PT_r_sole_back_left_z" = fadd double %".372", %".373"
  %"WD_r_sole_back_left_x" = fmul double %"OM_RAnkSag_y", %"dpt_r_sole_back_left_z"
  %".376" = fsub double 0x8000000000000000, %"OM_RAnkSag_y"
  %"WD_r_sole_back_left_z" = fmul double %".376", %"dpt_r_sole_back_left_x"
  %".378" = fadd double %"V_RAnkSag_x", %"WD_r_sole_back_left_x"
  %".379" = fmul double %"W_RAnkSag_00", %".378"
  %".380" = fadd double %"V_RAnkSag_z", %"WD_r_sole_back_left_z"
  %".381" = fmul double %"W_RAnkSag_02", %".380"
  %"V_0_5" = fadd double %".379", %".381"
  %".383" = fadd double %"V_RAnkSag_x", %"WD_r_sole_back_left_x"
  %".384" = fmul double %"W_RAnkSag_20", %".383"
  %".385" = fadd double %"V_RAnkSag_z", %"WD_r_sole_back_left_z"
  %".386" = fmul double %"W_RAnkSag_22", %".385"
  %"V_2_5" = fadd double %".384", %".386"
  %".388" = fmul double %"OM_RAnkSag_y", %"WD_r_sole_back_left_z"
  %".389" = fadd double %"Ap_RAnkSag_x", %".388"
  %".390" = fmul double %"W_RAnkSag_00", %".389"
  %".391" = fmul double %"OM_RAnkSag_y", %"WD_r_sole_back_left_x"
  %".392" = fsub double %"Ap_RAnkSag_z", %".391"
  %".393" = fmul double %"W_RAnkSag_02", %".392"
  %"JdQd_0_5" = fadd double %".390", %".393"
  %".395" = fmul double %"OM_RAnkSag_y", %"WD_r_sole_back_left_z"
  %".396" = fadd double %"Ap_RAnkSag_x", %".395"
  %".397" = fmul double %"W_RAnkSag_20", %".396"
  %".398" = fmul double %"OM_RAnkSag_y", %"WD_r_sole_back_left_x"
  %".399" = fsub double %"Ap_RAnkSag_z", %".398"
  %".400" = fmul double %"W_RAnkSag_22", %".399"
  %"JdQd_2_5" = fadd double %".397", %".400"
  %"J_4_0_2" = fsub double %"PT_r_sole_back_left_z", %"q_FB_T3"
  %"J_4_2_2" = fsub double %"q_FB_T1", %"PT_r_sole_back_left_x"
  %"J_4_0_3" = fsub double %"PT_r_sole_back_left_z", %"q_FB_T3"
  %"J_4_2_3" = fsub double %"q_FB_T1", %"PT_r_sole_back_left_x"
  %"J_4_0_4" = fsub double %"PT_r_sole_back_left_z", %"P_RKneeSag_z"
  %"J_4_2_4" = fsub double %"P_RKneeSag_x", %"PT_r_sole_back_left_x"
  %"J_4_0_5" = fsub double %"PT_r_sole_back_left_z", %"P_RAnkSag_z"
  %"J_4_2_5" = fsub double %"P_RAnkSag_x", %"PT_r_sole_back_left_x"
  %".410" = getelementptr inbounds double, double* %"params", i64 366
  %"dpt_r_sole_back_right_x" = load double, double* %".410"
  %".412" = fmul double %"W_RAnkSag_00", %"dpt_r_sole_back_right_x"
  %".413" = fadd double %"P_RAnkSag_x", %".412"
  %".414" = getelementptr inbounds double, double* %"params", i64 368
  %"dpt_r_sole_back_right_z" = load double, double* %".414"
  %".416" = fmul double %"W_RAnkSag_02", %"dpt_r_sole_back_right_z"
  %"PT_r_sole_back_right_x" = fadd double %".413", %".416"
  %".418" = getelementptr inbounds double, double* %"params", i64 367
  %"dpt_r_sole_back_right_y" = load double, double* %".418"
  %"PT_r_sole_back_right_y" = fadd double %"P_RKneeSag_y", %"dpt_r_sole_back_right_y"
  %".421" = fmul double %"W_RAnkSag_20", %"dpt_r_sole_back_right_x"
  %".422" = fadd double %"P_RAnkSag_z", %".421"
  %".423" = fmul double %"W_RAnkSag_22", %"dpt_r_sole_back_right_z"
  %"PT_r_sole_back_right_z" = fadd double %".422", %".423"
  %"WD_r_sole_back_right_x" = fmul double %"OM_RAnkSag_y", %"dpt_r_sole_back_right_z"
  %".426" = fsub double 0x8000000000000000, %"OM_RAnkSag_y"
  %"WD_r_sole_back_right_z" = fmul double %".426", %"dpt_r_sole_back_right_x"
  %".428" = fadd double %"V_RAnkSag_x", %"WD_r_sole_back_right_x"
  %".429" = fmul double %"W_RAnkSag_00", %".428"
  %".430" = fadd double %"V_RAnkSag_z", %"WD_r_sole_back_right_z"
  %".431" = fmul double %"W_RAnkSag_02", %".430"
  %"V_0_6" = fadd double %".429", %".431"
  %".433" = fadd double %"V_RAnkSag_x", %"WD_r_sole_back_right_x"
  %".434" = fmul double %"W_RAnkSag_20", %".433"
  %".435" = fadd double %"V_RAnkSag_z", %"WD_r_sole_back_right_z"
  %".436" = fmul double %"W_RAnkSag_22", %".435"
  %"V_2_6" = fadd double %".434", %".436"
  %".438" = fmul double %"OM_RAnkSag_y", %"WD_r_sole_back_right_z"
  %".439" = fadd double %"Ap_RAnkSag_x", %".438"
  %".440" = fmul double %"W_RAnkSag_00", %".439"
  %".441" = fmul double %"OM_RAnkSag_y", %"WD_r_sole_back_right_x"
  %".442" = fsub double %"Ap_RAnkSag_z", %".441"
  %".443" = fmul double %"W_RAnkSag_02", %".442"
  %"JdQd_0_6" = fadd double %".440", %".443"
  %".445" = fmul double %"OM_RAnkSag_y", %"WD_r_sole_back_right_z"
  %".446" = fadd double %"Ap_RAnkSag_x", %".445"
  %".447" = fmul double %"W_RAnkSag_20", %".446"
  %".448" = fmul double %"OM_RAnkSag_y", %"WD_r_sole_back_right_x"
  %".449" = fsub double %"Ap_RAnkSag_z", %".448"
  %".450" = fmul double %"W_RAnkSag_22", %".449"
  %"JdQd_2_6" = fadd double %".447", %".450"
  %"J_5_0_2" = fsub double %"PT_r_sole_back_right_z", %"q_FB_T3"
  %"J_5_2_2" = fsub double %"q_FB_T1", %"PT_r_sole_back_right_x"
  %"J_5_0_3" = fsub double %"PT_r_sole_back_right_z", %"q_FB_T3"
  %"J_5_2_3" = fsub double %"q_FB_T1", %"PT_r_sole_back_right_x"
  %"J_5_0_4" = fsub double %"PT_r_sole_back_right_z", %"P_RKneeSag_z"
  %"J_5_2_4" = fsub double %"P_RKneeSag_x", %"PT_r_sole_back_right_x"
  %"J_5_0_5" = fsub double %"PT_r_sole_back_right_z", %"P_RAnkSag_z"
  %"J_5_2_5" = fsub double %"P_RAnkSag_x", %"PT_r_sole_back_right_x"
  %".460" = getelementptr inbounds double, double* %"params", i64 371
  %"dpt_r_sole_z" = load double, double* %".460"
  %".462" = fmul double %"W_RAnkSag_02", %"dpt_r_sole_z"
  %"PT_r_sole_x" = fadd double %"P_RAnkSag_x", %".462"
  %".464" = fmul double %"W_RAnkSag_22", %"dpt_r_sole_z"
  %"PT_r_sole_z" = fadd double %"P_RAnkSag_z", %".464"
  %"WD_r_sole_x" = fmul double %"OM_RAnkSag_y", %"dpt_r_sole_z"
  %".467" = fmul double %"V_RAnkSag_z", %"W_RAnkSag_02"
  %".468" = fadd double %"V_RAnkSag_x", %"WD_r_sole_x"
  %".469" = fmul double %"W_RAnkSag_00", %".468"
  %"V_0_7" = fadd double %".467", %".469"
  %".471" = fmul double %"V_RAnkSag_z", %"W_RAnkSag_22"
  %".472" = fadd double %"V_RAnkSag_x", %"WD_r_sole_x"
  %".473" = fmul double %"W_RAnkSag_20", %".472"
  %"V_2_7" = fadd double %".471", %".473"
  %".475" = fmul double %"Ap_RAnkSag_x", %"W_RAnkSag_00"
  %".476" = fmul double %"OM_RAnkSag_y", %"WD_r_sole_x"
  %".477" = fsub double %"Ap_RAnkSag_z", %".476"
  %".478" = fmul double %"W_RAnkSag_02", %".477"
  %"JdQd_0_7" = fadd double %".475", %".478"
  %".480" = fmul double %"Ap_RAnkSag_x", %"W_RAnkSag_20"
  %".481" = fmul double %"OM_RAnkSag_y", %"WD_r_sole_x"
  %".482" = fsub double %"Ap_RAnkSag_z", %".481"
  %".483" = fmul double %"W_RAnkSag_22", %".482"
  %"JdQd_2_7" = fadd double %".480", %".483"
  %"J_6_0_2" = fsub double %"PT_r_sole_z", %"q_FB_T3"
  %"J_6_2_2" = fsub double %"q_FB_T1", %"PT_r_sole_x"
  %"J_6_0_3" = fsub double %"PT_r_sole_z", %"q_FB_T3"
  %"J_6_2_3" = fsub double %"q_FB_T1", %"PT_r_sole_x"
  %"J_6_0_4" = fsub double %"PT_r_sole_z", %"P_RKneeSag_z"
  %"J_6_2_4" = fsub double %"P_RKneeSag_x", %"PT_r_sole_x"
  %"J_6_0_5" = fsub double %"PT_r_sole_z", %"P_RAnkSag_z"
  %"J_6_2_5" = fsub double %"P_RAnkSag_x", %"PT_r_sole_x"
  %".493" = getelementptr inbounds double, double* %"params", i64 374
  %"dpt_r_leg_ft_z" = load double, double* %".493"
  %".495" = fmul double %"W_RAnkSag_02", %"dpt_r_leg_ft_z"
  %"PT_r_leg_ft_x" = fadd double %"P_RAnkSag_x", %".495"
  %".497" = fmul double %"W_RAnkSag_22", %"dpt_r_leg_ft_z"
  %"PT_r_leg_ft_z" = fadd double %"P_RAnkSag_z", %".497"
  %"WD_r_leg_ft_x" = fmul double %"OM_RAnkSag_y", %"dpt_r_leg_ft_z"
  %".500" = fmul double %"V_RAnkSag_z", %"W_RAnkSag_02"
  %".501" = fadd double %"V_RAnkSag_x", %"WD_r_leg_ft_x"
  %".502" = fmul double %"W_RAnkSag_00", %".501"
  %"V_0_8" = fadd double %".500", %".502"
  %".504" = fmul double %"V_RAnkSag_z", %"W_RAnkSag_22"
  %".505" = fadd double %"V_RAnkSag_x", %"WD_r_leg_ft_x"
  %".506" = fmul double %"W_RAnkSag_20", %".505"
  %"V_2_8" = fadd double %".504", %".506"
  %".508" = fmul double %"Ap_RAnkSag_x", %"W_RAnkSag_00"
  %".509" = fmul double %"OM_RAnkSag_y", %"WD_r_leg_ft_x"
  %".510" = fsub double %"Ap_RAnkSag_z", %".509"
  %".511" = fmul double %"W_RAnkSag_02", %".510"
  %"JdQd_0_8" = fadd double %".508", %".511"
  %".513" = fmul double %"Ap_RAnkSag_x", %"W_RAnkSag_20"
  %".514" = fmul double %"OM_RAnkSag_y", %"WD_r_leg_ft_x"
  %".515" = fsub double %"Ap_RAnkSag_z", %".514"
  %".516" = fmul double %"W_RAnkSag_22", %".515"
  %"JdQd_2_8" = fadd double %".513", %".516"
  %"J_7_0_2" = fsub double %"PT_r_leg_ft_z", %"q_FB_T3"
  %"J_7_2_2" = fsub double %"q_FB_T1", %"PT_r_leg_ft_x"
  %"J_7_0_3" = fsub double %"PT_r_leg_ft_z", %"q_FB_T3"
  %"J_7_2_3" = fsub double %"q_FB_T1", %"PT_r_leg_ft_x"
  %"J_7_0_4" = fsub double %"PT_r_leg_ft_z", %"P_RKneeSag_z"
  %"J_7_2_4" = fsub double %"P_RKneeSag_x", %"PT_r_leg_ft_x"
  %"J_7_0_5" = fsub double %"PT_r_leg_ft_z", %"P_RAnkSag_z"
  %"J_7_2_5" = fsub double %"P_RAnkSag_x", %"PT_r_leg_ft_x"
  %".526" = fmul double %"V_RAnkSag_x", %"W_RAnkSag_00"
  %".527" = fmul double %"V_RAnkSag_z", %"W_RAnkSag_02"
  %"V_0_9" = fadd double %".526", %".527"
  %".529" = fmul double %"V_RAnkSag_x", %"W_RAnkSag_20"
  %".530" = fmul double %"V_RAnkSag_z", %"W_RAnkSag_22"
  %"V_2_9" = fadd double %".529", %".530"
  %".532" = fmul double %"Ap_RAnkSag_x", %"W_RAnkSag_00"
  %".533" = fmul double %"Ap_RAnkSag_z", %"W_RAnkSag_02"
  %"JdQd_0_9" = fadd double %".532", %".533"
  %".535" = fmul double %"Ap_RAnkSag_x", %"W_RAnkSag_20"
  %".536" = fmul double %"Ap_RAnkSag_z", %"W_RAnkSag_22"
  %"JdQd_2_9" = fadd double %".535", %".536"
  %"J_8_0_2" = fsub double %"P_RAnkSag_z", %"q_FB_T3"
  %"J_8_2_2" = fsub double %"q_FB_T1", %"P_RAnkSag_x"
  %"J_8_0_3" = fsub double %"P_RAnkSag_z", %"q_FB_T3"
  %"J_8_2_3" = fsub double %"q_FB_T1", %"P_RAnkSag_x"
  %"J_8_0_4" = fsub double %"P_RAnkSag_z", %"P_RKneeSag_z"
  %"J_8_2_4" = fsub double %"P_RKneeSag_x", %"P_RAnkSag_x"
  %".544" = getelementptr inbounds double, double* %"q", i64 6
  %".545" = load double, double* %".544"
  %"C_LHipSag" = call double @"llvm.cos.f64"(double %".545")
  %".547" = fmul double %"C_FB_R2", %"C_LHipSag"
  %".548" = getelementptr inbounds double, double* %"q", i64 6
  %".549" = load double, double* %".548"
  %"S_LHipSag" = call double @"llvm.sin.f64"(double %".549")
  %".551" = fmul double %"S_FB_R2", %"S_LHipSag"
  %"W_LHipSag_00" = fsub double %".547", %".551"
  %".553" = fmul double %"C_FB_R2", %"S_LHipSag"
  %".554" = fmul double %"C_LHipSag", %"S_FB_R2"
  %"W_LHipSag_02" = fadd double %".553", %".554"
  %".556" = getelementptr inbounds double, double* %"q", i64 7
  %".557" = load double, double* %".556"
  %"C_LKneeSag" = call double @"llvm.cos.f64"(double %".557")
  %".559" = fmul double %"C_LKneeSag", %"W_LHipSag_00"
  %".560" = getelementptr inbounds double, double* %"q", i64 7
  %".561" = load double, double* %".560"
  %"S_LKneeSag" = call double @"llvm.sin.f64"(double %".561")
  %".563" = fmul double %"S_LKneeSag", %"W_LHipSag_02"
  %"W_LKneeSag_00" = fsub double %".559", %".563"
  %".565" = fmul double %"C_LKneeSag", %"W_LHipSag_02"
  %".566" = fmul double %"S_LKneeSag", %"W_LHipSag_00"
  %"W_LKneeSag_02" = fadd double %".565", %".566"
  %".568" = getelementptr inbounds double, double* %"q", i64 8
  %".569" = load double, double* %".568"
  %"C_LAnkSag" = call double @"llvm.cos.f64"(double %".569")
  %".571" = fmul double %"C_LAnkSag", %"W_LKneeSag_00"
  %".572" = getelementptr inbounds double, double* %"q", i64 8
  %".573" = load double, double* %".572"
  %"S_LAnkSag" = call double @"llvm.sin.f64"(double %".573")
  %".575" = fmul double %"S_LAnkSag", %"W_LKneeSag_02"
  %"W_LAnkSag_00" = fsub double %".571", %".575"
  %".577" = fmul double %"C_LAnkSag", %"W_LKneeSag_02"
  %".578" = fmul double %"S_LAnkSag", %"W_LKneeSag_00"
  %"W_LAnkSag_02" = fadd double %".577", %".578"
  %".580" = getelementptr inbounds double, double* %"params", i64 132
  %"d_LLowLeg_z" = load double, double* %".580"
  %".582" = getelementptr inbounds double, double* %"params", i64 119
  %"d_LThighLowLeg_z" = load double, double* %".582"
  %".584" = fadd double %"d_LLowLeg_z", %"d_LThighLowLeg_z"
  %".585" = fmul double %"W_LHipSag_02", %".584"
  %"P_LKneeSag_x" = fadd double %"q_FB_T1", %".585"
  %".587" = getelementptr inbounds double, double* %"params", i64 145
  %"d_LFootmot_z" = load double, double* %".587"
  %".589" = fmul double %"W_LKneeSag_02", %"d_LFootmot_z"
  %"P_LAnkSag_x" = fadd double %"P_LKneeSag_x", %".589"
  %".591" = getelementptr inbounds double, double* %"params", i64 378
  %"dpt_l_heel_x" = load double, double* %".591"
  %".593" = fmul double %"W_LAnkSag_00", %"dpt_l_heel_x"
  %".594" = fadd double %"P_LAnkSag_x", %".593"
  %".595" = getelementptr inbounds double, double* %"params", i64 380
  %"dpt_l_heel_z" = load double, double* %".595"
  %".597" = fmul double %"W_LAnkSag_02", %"dpt_l_heel_z"
  %"PT_l_heel_x" = fadd double %".594", %".597"
  %".599" = getelementptr inbounds double, double* %"params", i64 92
  %"d_LHipMot_y" = load double, double* %".599"
  %".601" = getelementptr inbounds double, double* %"params", i64 105
  %"d_LThighUpLeg_y" = load double, double* %".601"
  %"P_LKneeSag_y" = fadd double %"d_LHipMot_y", %"d_LThighUpLeg_y"
  %".604" = fsub double 0x8000000000000000, %"C_FB_R2"
  %".605" = fmul double %".604", %"S_LHipSag"
  %".606" = fmul double %"C_LHipSag", %"S_FB_R2"
  %"W_LHipSag_20" = fsub double %".605", %".606"
  %".608" = fmul double %"C_FB_R2", %"C_LHipSag"
  %".609" = fmul double %"S_FB_R2", %"S_LHipSag"
  %"W_LHipSag_22" = fsub double %".608", %".609"
  %".611" = fmul double %"C_LKneeSag", %"W_LHipSag_20"
  %".612" = fmul double %"S_LKneeSag", %"W_LHipSag_22"
  %"W_LKneeSag_20" = fsub double %".611", %".612"
  %".614" = fmul double %"C_LKneeSag", %"W_LHipSag_22"
  %".615" = fmul double %"S_LKneeSag", %"W_LHipSag_20"
  %"W_LKneeSag_22" = fadd double %".614", %".615"
  %".617" = fmul double %"C_LAnkSag", %"W_LKneeSag_20"
  %".618" = fmul double %"S_LAnkSag", %"W_LKneeSag_22"
  %"W_LAnkSag_20" = fsub double %".617", %".618"
  %".620" = fmul double %"C_LAnkSag", %"W_LKneeSag_22"
  %".621" = fmul double %"S_LAnkSag", %"W_LKneeSag_20"
  %"W_LAnkSag_22" = fadd double %".620", %".621"
  %".623" = fadd double %"d_LLowLeg_z", %"d_LThighLowLeg_z"
  %".624" = fmul double %"W_LHipSag_22", %".623"
  %"P_LKneeSag_z" = fadd double %"q_FB_T3", %".624"
  %".626" = fmul double %"W_LKneeSag_22", %"d_LFootmot_z"
  %"P_LAnkSag_z" = fadd double %"P_LKneeSag_z", %".626"
  %".628" = fmul double %"W_LAnkSag_20", %"dpt_l_heel_x"
  %".629" = fadd double %"P_LAnkSag_z", %".628"
  %".630" = fmul double %"W_LAnkSag_22", %"dpt_l_heel_z"
  %"PT_l_heel_z" = fadd double %".629", %".630"
  %".632" = getelementptr inbounds double, double* %"qd", i64 6
  %"qd_LHipSag" = load double, double* %".632"
  %"OM_LHipSag_y" = fadd double %"qd_FB_R2", %"qd_LHipSag"
  %".635" = getelementptr inbounds double, double* %"qd", i64 7
  %"qd_LKneeSag" = load double, double* %".635"
  %"OM_LKneeSag_y" = fadd double %"OM_LHipSag_y", %"qd_LKneeSag"
  %".638" = fmul double %"C_LHipSag", %"V_FB_R2_x"
  %".639" = fmul double %"S_LHipSag", %"V_FB_R2_z"
  %"V_LHipSag_x" = fsub double %".638", %".639"
  %".641" = fmul double %"C_LHipSag", %"V_FB_R2_z"
  %".642" = fmul double %"S_LHipSag", %"V_FB_R2_x"
  %"V_LHipSag_z" = fadd double %".641", %".642"
  %".644" = fadd double %"d_LLowLeg_z", %"d_LThighLowLeg_z"
  %".645" = fmul double %"OM_LHipSag_y", %".644"
  %".646" = fadd double %"V_LHipSag_x", %".645"
  %".647" = fmul double %"C_LKneeSag", %".646"
  %".648" = fmul double %"S_LKneeSag", %"V_LHipSag_z"
  %"V_LKneeSag_x" = fsub double %".647", %".648"
  %".650" = fmul double %"C_LKneeSag", %"V_LHipSag_z"
  %".651" = fadd double %"d_LLowLeg_z", %"d_LThighLowLeg_z"
  %".652" = fmul double %"OM_LHipSag_y", %".651"
  %".653" = fadd double %"V_LHipSag_x", %".652"
  %".654" = fmul double %"S_LKneeSag", %".653"
  %"V_LKneeSag_z" = fadd double %".650", %".654"
  %".656" = fmul double %"OM_LKneeSag_y", %"d_LFootmot_z"
  %".657" = fadd double %"V_LKneeSag_x", %".656"
  %".658" = fmul double %"C_LAnkSag", %".657"
  %".659" = fmul double %"S_LAnkSag", %"V_LKneeSag_z"
  %"V_LAnkSag_x" = fsub double %".658", %".659"
  %".661" = fmul double %"C_LAnkSag", %"V_LKneeSag_z"
  %".662" = fmul double %"OM_LKneeSag_y", %"d_LFootmot_z"
  %".663" = fadd double %"V_LKneeSag_x", %".662"
  %".664" = fmul double %"S_LAnkSag", %".663"
  %"V_LAnkSag_z" = fadd double %".661", %".664"
  %".666" = getelementptr inbounds double, double* %"qd", i64 8
  %"qd_LAnkSag" = load double, double* %".666"
  %"OM_LAnkSag_y" = fadd double %"OM_LKneeSag_y", %"qd_LAnkSag"
  %"WD_l_heel_x" = fmul double %"OM_LAnkSag_y", %"dpt_l_heel_z"
  %".670" = fsub double 0x8000000000000000, %"OM_LAnkSag_y"
  %"WD_l_heel_z" = fmul double %".670", %"dpt_l_heel_x"
  %".672" = fadd double %"V_LAnkSag_x", %"WD_l_heel_x"
  %".673" = fmul double %"W_LAnkSag_00", %".672"
  %".674" = fadd double %"V_LAnkSag_z", %"WD_l_heel_z"
  %".675" = fmul double %"W_LAnkSag_02", %".674"
  %"V_0_10" = fadd double %".673", %".675"
  %".677" = fadd double %"V_LAnkSag_x", %"WD_l_heel_x"
  %".678" = fmul double %"W_LAnkSag_20", %".677"
  %".679" = fadd double %"V_LAnkSag_z", %"WD_l_heel_z"
  %".680" = fmul double %"W_LAnkSag_22", %".679"
  %"V_2_10" = fadd double %".678", %".680"
  %".682" = fadd double %"d_LLowLeg_z", %"d_LThighLowLeg_z"
  %"WR_LKneeSag_x" = fmul double %"OM_LHipSag_y", %".682"
  %".684" = fmul double %"OM_LHipSag_y", %"S_LKneeSag"
  %"Ap_LKneeSag_x" = fmul double %".684", %"WR_LKneeSag_x"
  %".686" = fsub double 0x8000000000000000, %"C_LKneeSag"
  %".687" = fmul double %".686", %"OM_LHipSag_y"
  %"Ap_LKneeSag_z" = fmul double %".687", %"WR_LKneeSag_x"
  %"WR_LAnkSag_x" = fmul double %"OM_LKneeSag_y", %"d_LFootmot_z"
  %".690" = fmul double %"Ap_LKneeSag_x", %"C_LAnkSag"
  %".691" = fmul double %"OM_LKneeSag_y", %"WR_LAnkSag_x"
  %".692" = fsub double %"Ap_LKneeSag_z", %".691"
  %".693" = fmul double %"S_LAnkSag", %".692"
  %"Ap_LAnkSag_x" = fsub double %".690", %".693"
  %".695" = fmul double %"Ap_LKneeSag_x", %"S_LAnkSag"
  %".696" = fmul double %"OM_LKneeSag_y", %"WR_LAnkSag_x"
  %".697" = fsub double %"Ap_LKneeSag_z", %".696"
  %".698" = fmul double %"C_LAnkSag", %".697"
  %"Ap_LAnkSag_z" = fadd double %".695", %".698"
  %".700" = fmul double %"OM_LAnkSag_y", %"WD_l_heel_z"
  %".701" = fadd double %"Ap_LAnkSag_x", %".700"
  %".702" = fmul double %"W_LAnkSag_00", %".701"
  %".703" = fmul double %"OM_LAnkSag_y", %"WD_l_heel_x"
  %".704" = fsub double %"Ap_LAnkSag_z", %".703"
  %".705" = fmul double %"W_LAnkSag_02", %".704"
  %"JdQd_0_10" = fadd double %".702", %".705"
  %".707" = fmul double %"OM_LAnkSag_y", %"WD_l_heel_z"
  %".708" = fadd double %"Ap_LAnkSag_x", %".707"
  %".709" = fmul double %"W_LAnkSag_20", %".708"
  %".710" = fmul double %"OM_LAnkSag_y", %"WD_l_heel_x"
  %".711" = fsub double %"Ap_LAnkSag_z", %".710"
  %".712" = fmul double %"W_LAnkSag_22", %".711"
  %"JdQd_2_10" = fadd double %".709", %".712"
  %"J_9_0_2" = fsub double %"PT_l_heel_z", %"q_FB_T3"
  %"J_9_2_2" = fsub double %"q_FB_T1", %"PT_l_heel_x"
  %"J_9_0_6" = fsub double %"PT_l_heel_z", %"q_FB_T3"
  %"J_9_2_6" = fsub double %"q_FB_T1", %"PT_l_heel_x"
  %"J_9_0_7" = fsub double %"PT_l_heel_z", %"P_LKneeSag_z"
  %"J_9_2_7" = fsub double %"P_LKneeSag_x", %"PT_l_heel_x"
  %"J_9_0_8" = fsub double %"PT_l_heel_z", %"P_LAnkSag_z"
  %"J_9_2_8" = fsub double %"P_LAnkSag_x", %"PT_l_heel_x"
  %".722" = getelementptr inbounds double, double* %"params", i64 381
  %"dpt_l_ball_x" = load double, double* %".722"
  %".724" = fmul double %"W_LAnkSag_00", %"dpt_l_ball_x"
  %".725" = fadd double %"P_LAnkSag_x", %".724"
  %".726" = getelementptr inbounds double, double* %"params", i64 383
  %"dpt_l_ball_z" = load double, double* %".726"
  %".728" = fmul double %"W_LAnkSag_02", %"dpt_l_ball_z"
  %"PT_l_ball_x" = fadd double %".725", %".728"
  %".730" = fmul double %"W_LAnkSag_20", %"dpt_l_ball_x"
  %".731" = fadd double %"P_LAnkSag_z", %".730"
  %".732" = fmul double %"W_LAnkSag_22", %"dpt_l_ball_z"
  %"PT_l_ball_z" = fadd double %".731", %".732"
  %"WD_l_ball_x" = fmul double %"OM_LAnkSag_y", %"dpt_l_ball_z"
  %".735" = fsub double 0x8000000000000000, %"OM_LAnkSag_y"
  %"WD_l_ball_z" = fmul double %".735", %"dpt_l_ball_x"
  %".737" = fadd double %"V_LAnkSag_x", %"WD_l_ball_x"
  %".738" = fmul double %"W_LAnkSag_00", %".737"
  %".739" = fadd double %"V_LAnkSag_z", %"WD_l_ball_z"
  %".740" = fmul double %"W_LAnkSag_02", %".739"
  %"V_0_11" = fadd double %".738", %".740"
  %".742" = fadd double %"V_LAnkSag_x", %"WD_l_ball_x"
  %".743" = fmul double %"W_LAnkSag_20", %".742"
  %".744" = fadd double %"V_LAnkSag_z", %"WD_l_ball_z"
  %".745" = fmul double %"W_LAnkSag_22", %".744"
  %"V_2_11" = fadd double %".743", %".745"
  %".747" = fmul double %"OM_LAnkSag_y", %"WD_l_ball_z"
  %".748" = fadd double %"Ap_LAnkSag_x", %".747"
  %".749" = fmul double %"W_LAnkSag_00", %".748"
  %".750" = fmul double %"OM_LAnkSag_y", %"WD_l_ball_x"
  %".751" = fsub double %"Ap_LAnkSag_z", %".750"
  %".752" = fmul double %"W_LAnkSag_02", %".751"
  %"JdQd_0_11" = fadd double %".749", %".752"
  %".754" = fmul double %"OM_LAnkSag_y", %"WD_l_ball_z"
  %".755" = fadd double %"Ap_LAnkSag_x", %".754"
  %".756" = fmul double %"W_LAnkSag_20", %".755"
  %".757" = fmul double %"OM_LAnkSag_y", %"WD_l_ball_x"
  %".758" = fsub double %"Ap_LAnkSag_z", %".757"
  %".759" = fmul double %"W_LAnkSag_22", %".758"
  %"JdQd_2_11" = fadd double %".756", %".759"
  %"J_10_0_2" = fsub double %"PT_l_ball_z", %"q_FB_T3"
  %"J_10_2_2" = fsub double %"q_FB_T1", %"PT_l_ball_x"
  %"J_10_0_6" = fsub double %"PT_l_ball_z", %"q_FB_T3"
  %"J_10_2_6" = fsub double %"q_FB_T1", %"PT_l_ball_x"
  %"J_10_0_7" = fsub double %"PT_l_ball_z", %"P_LKneeSag_z"
  %"J_10_2_7" = fsub double %"P_LKneeSag_x", %"PT_l_ball_x"
  %"J_10_0_8" = fsub double %"PT_l_ball_z", %"P_LAnkSag_z"
  %"J_10_2_8" = fsub double %"P_LAnkSag_x", %"PT_l_ball_x"
  %".769" = getelementptr inbounds double, double* %"params", i64 384
  %"dpt_l_sole_front_left_x" = load double, double* %".769"
  %".771" = fmul double %"W_LAnkSag_00", %"dpt_l_sole_front_left_x"
  %".772" = fadd double %"P_LAnkSag_x", %".771"
  %".773" = getelementptr inbounds double, double* %"params", i64 386
  %"dpt_l_sole_front_left_z" = load double, double* %".773"
  %".775" = fmul double %"W_LAnkSag_02", %"dpt_l_sole_front_left_z"
  %"PT_l_sole_front_left_x" = fadd double %".772", %".775"
  %".777" = getelementptr inbounds double, double* %"params", i64 385
  %"dpt_l_sole_front_left_y" = load double, double* %".777"
  %"PT_l_sole_front_left_y" = fadd double %"P_LKneeSag_y", %"dpt_l_sole_front_left_y"
  %".780" = fmul double %"W_LAnkSag_20", %"dpt_l_sole_front_left_x"
  %".781" = fadd double %"P_LAnkSag_z", %".780"
  %".782" = fmul double %"W_LAnkSag_22", %"dpt_l_sole_front_left_z"
  %"PT_l_sole_front_left_z" = fadd double %".781", %".782"
  %"WD_l_sole_front_left_x" = fmul double %"OM_LAnkSag_y", %"dpt_l_sole_front_left_z"
  %".785" = fsub double 0x8000000000000000, %"OM_LAnkSag_y"
  %"WD_l_sole_front_left_z" = fmul double %".785", %"dpt_l_sole_front_left_x"
  %".787" = fadd double %"V_LAnkSag_x", %"WD_l_sole_front_left_x"
  %".788" = fmul double %"W_LAnkSag_00", %".787"
  %".789" = fadd double %"V_LAnkSag_z", %"WD_l_sole_front_left_z"
  %".790" = fmul double %"W_LAnkSag_02", %".789"
  %"V_0_12" = fadd double %".788", %".790"
  %".792" = fadd double %"V_LAnkSag_x", %"WD_l_sole_front_left_x"
  %".793" = fmul double %"W_LAnkSag_20", %".792"
  %".794" = fadd double %"V_LAnkSag_z", %"WD_l_sole_front_left_z"
  %".795" = fmul double %"W_LAnkSag_22", %".794"
  %"V_2_12" = fadd double %".793", %".795"
  %".797" = fmul double %"OM_LAnkSag_y", %"WD_l_sole_front_left_z"
  %".798" = fadd double %"Ap_LAnkSag_x", %".797"
  %".799" = fmul double %"W_LAnkSag_00", %".798"
  %".800" = fmul double %"OM_LAnkSag_y", %"WD_l_sole_front_left_x"
  %".801" = fsub double %"Ap_LAnkSag_z", %".800"
  %".802" = fmul double %"W_LAnkSag_02", %".801"
  %"JdQd_0_12" = fadd double %".799", %".802"
  %".804" = fmul double %"OM_LAnkSag_y", %"WD_l_sole_front_left_z"
  %".805" = fadd double %"Ap_LAnkSag_x", %".804"
  %".806" = fmul double %"W_LAnkSag_20", %".805"
  %".807" = fmul double %"OM_LAnkSag_y", %"WD_l_sole_front_left_x"
  %".808" = fsub double %"Ap_LAnkSag_z", %".807"
  %".809" = fmul double %"W_LAnkSag_22", %".808"
  %"JdQd_2_12" = fadd double %".806", %".809"
  %"J_11_0_2" = fsub double %"PT_l_sole_front_left_z", %"q_FB_T3"
  %"J_11_2_2" = fsub double %"q_FB_T1", %"PT_l_sole_front_left_x"
  %"J_11_0_6" = fsub double %"PT_l_sole_front_left_z", %"q_FB_T3"
  %"J_11_2_6" = fsub double %"q_FB_T1", %"PT_l_sole_front_left_x"
  %"J_11_0_7" = fsub double %"PT_l_sole_front_left_z", %"P_LKneeSag_z"
  %"J_11_2_7" = fsub double %"P_LKneeSag_x", %"PT_l_sole_front_left_x"
  %"J_11_0_8" = fsub double %"PT_l_sole_front_left_z", %"P_LAnkSag_z"
  %"J_11_2_8" = fsub double %"P_LAnkSag_x", %"PT_l_sole_front_left_x"
  %".819" = getelementptr inbounds double, double* %"params", i64 387
  %"dpt_l_sole_front_right_x" = load double, double* %".819"
  %".821" = fmul double %"W_LAnkSag_00", %"dpt_l_sole_front_right_x"
  %".822" = fadd double %"P_LAnkSag_x", %".821"
  %".823" = getelementptr inbounds double, double* %"params", i64 389
  %"dpt_l_sole_front_right_z" = load double, double* %".823"
  %".825" = fmul double %"W_LAnkSag_02", %"dpt_l_sole_front_right_z"
  %"PT_l_sole_front_right_x" = fadd double %".822", %".825"
  %".827" = getelementptr inbounds double, double* %"params", i64 388
  %"dpt_l_sole_front_right_y" = load double, double* %".827"
  %"PT_l_sole_front_right_y" = fadd double %"P_LKneeSag_y", %"dpt_l_sole_front_right_y"
  %".830" = fmul double %"W_LAnkSag_20", %"dpt_l_sole_front_right_x"
  %".831" = fadd double %"P_LAnkSag_z", %".830"
  %".832" = fmul double %"W_LAnkSag_22", %"dpt_l_sole_front_right_z"
  %"PT_l_sole_front_right_z" = fadd double %".831", %".832"
  %"WD_l_sole_front_right_x" = fmul double %"OM_LAnkSag_y", %"dpt_l_sole_front_right_z"
  %".835" = fsub double 0x8000000000000000, %"OM_LAnkSag_y"
  %"WD_l_sole_front_right_z" = fmul double %".835", %"dpt_l_sole_front_right_x"
  %".837" = fadd double %"V_LAnkSag_x", %"WD_l_sole_front_right_x"
  %".838" = fmul double %"W_LAnkSag_00", %".837"
  %".839" = fadd double %"V_LAnkSag_z", %"WD_l_sole_front_right_z"
  %".840" = fmul double %"W_LAnkSag_02", %".839"
  %"V_0_13" = fadd double %".838", %".840"
  %".842" = fadd double %"V_LAnkSag_x", %"WD_l_sole_front_right_x"
  %".843" = fmul double %"W_LAnkSag_20", %".842"
  %".844" = fadd double %"V_LAnkSag_z", %"WD_l_sole_front_right_z"
  %".845" = fmul double %"W_LAnkSag_22", %".844"
  %"V_2_13" = fadd double %".843", %".845"
  %".847" = fmul double %"OM_LAnkSag_y", %"WD_l_sole_front_right_z"
  %".848" = fadd double %"Ap_LAnkSag_x", %".847"
  %".849" = fmul double %"W_LAnkSag_00", %".848"
  %".850" = fmul double %"OM_LAnkSag_y", %"WD_l_sole_front_right_x"
  %".851" = fsub double %"Ap_LAnkSag_z", %".850"
  %".852" = fmul double %"W_LAnkSag_02", %".851"
  %"JdQd_0_13" = fadd double %".849", %".852"
  %".854" = fmul double %"OM_LAnkSag_y", %"WD_l_sole_front_right_z"
  %".855" = fadd double %"Ap_LAnkSag_x", %".854"
  %".856" = fmul double %"W_LAnkSag_20", %".855"
  %".857" = fmul double %"OM_LAnkSag_y", %"WD_l_sole_front_right_x"
  %".858" = fsub double %"Ap_LAnkSag_z", %".857"
  %".859" = fmul double %"W_LAnkSag_22", %".858"
  %"JdQd_2_13" = fadd double %".856", %".859"
  %"J_12_0_2" = fsub double %"PT_l_sole_front_right_z", %"q_FB_T3"
  %"J_12_2_2" = fsub double %"q_FB_T1", %"PT_l_sole_front_right_x"
  %"J_12_0_6" = fsub double %"PT_l_sole_front_right_z", %"q_FB_T3"
  %"J_12_2_6" = fsub double %"q_FB_T1", %"PT_l_sole_front_right_x"
  %"J_12_0_7" = fsub double %"PT_l_sole_front_right_z", %"P_LKneeSag_z"
  %"J_12_2_7" = fsub double %"P_LKneeSag_x", %"PT_l_sole_front_right_x"
  %"J_12_0_8" = fsub double %"PT_l_sole_front_right_z", %"P_LAnkSag_z"
  %"J_12_2_8" = fsub double %"P_LAnkSag_x", %"PT_l_sole_front_right_x"
  %".869" = getelementptr inbounds double, double* %"params", i64 390
  %"dpt_l_sole_back_left_x" = load double, double* %".869"
  %".871" = fmul double %"W_LAnkSag_00", %"dpt_l_sole_back_left_x"
  %".872" = fadd double %"P_LAnkSag_x", %".871"
  %".873" = getelementptr inbounds double, double* %"params", i64 392
  %"dpt_l_sole_back_left_z" = load double, double* %".873"
  %".875" = fmul double %"W_LAnkSag_02", %"dpt_l_sole_back_left_z"
  %"PT_l_sole_back_left_x" = fadd double %".872", %".875"
  %".877" = getelementptr inbounds double, double* %"params", i64 391
  %"dpt_l_sole_back_left_y" = load double, double* %".877"
  %"PT_l_sole_back_left_y" = fadd double %"P_LKneeSag_y", %"dpt_l_sole_back_left_y"
  %".880" = fmul double %"W_LAnkSag_20", %"dpt_l_sole_back_left_x"
  %".881" = fadd double %"P_LAnkSag_z", %".880"
  %".882" = fmul double %"W_LAnkSag_22", %"dpt_l_sole_back_left_z"
  %"PT_l_sole_back_left_z" = fadd double %".881", %".882"
  %"WD_l_sole_back_left_x" = fmul double %"OM_LAnkSag_y", %"dpt_l_sole_back_left_z"
  %".885" = fsub double 0x8000000000000000, %"OM_LAnkSag_y"
  %"WD_l_sole_back_left_z" = fmul double %".885", %"dpt_l_sole_back_left_x"
  %".887" = fadd double %"V_LAnkSag_x", %"WD_l_sole_back_left_x"
  %".888" = fmul double %"W_LAnkSag_00", %".887"
  %".889" = fadd double %"V_LAnkSag_z", %"WD_l_sole_back_left_z"
  %".890" = fmul double %"W_LAnkSag_02", %".889"
  %"V_0_14" = fadd double %".888", %".890"
  %".892" = fadd double %"V_LAnkSag_x", %"WD_l_sole_back_left_x"
  %".893" = fmul double %"W_LAnkSag_20", %".892"
  %".894" = fadd double %"V_LAnkSag_z", %"WD_l_sole_back_left_z"
  %".895" = fmul double %"W_LAnkSag_22", %".894"
  %"V_2_14" = fadd double %".893", %".895"
  %".897" = fmul double %"OM_LAnkSag_y", %"WD_l_sole_back_left_z"
  %".898" = fadd double %"Ap_LAnkSag_x", %".897"
  %".899" = fmul double %"W_LAnkSag_00", %".898"
  %".900" = fmul double %"OM_LAnkSag_y", %"WD_l_sole_back_left_x"
  %".901" = fsub double %"Ap_LAnkSag_z", %".900"
  %".902" = fmul double %"W_LAnkSag_02", %".901"
  %"JdQd_0_14" = fadd double %".899", %".902"
  %".904" = fmul double %"OM_LAnkSag_y", %"WD_l_sole_back_left_z"
  %".905" = fadd double %"Ap_LAnkSag_x", %".904"
  %".906" = fmul double %"W_LAnkSag_20", %".905"
  %".907" = fmul double %"OM_LAnkSag_y", %"WD_l_sole_back_left_x"
  %".908" = fsub double %"Ap_LAnkSag_z", %".907"
  %".909" = fmul double %"W_LAnkSag_22", %".908"
  %"JdQd_2_14" = fadd double %".906", %".909"
  %"J_13_0_2" = fsub double %"PT_l_sole_back_left_z", %"q_FB_T3"
  %"J_13_2_2" = fsub double %"q_FB_T1", %"PT_l_sole_back_left_x"
  %"J_13_0_6" = fsub double %"PT_l_sole_back_left_z", %"q_FB_T3"
  %"J_13_2_6" = fsub double %"q_FB_T1", %"PT_l_sole_back_left_x"
  %"J_13_0_7" = fsub double %"PT_l_sole_back_left_z", %"P_LKneeSag_z"
  %"J_13_2_7" = fsub double %"P_LKneeSag_x", %"PT_l_sole_back_left_x"
  %"J_13_0_8" = fsub double %"PT_l_sole_back_left_z", %"P_LAnkSag_z"
  %"J_13_2_8" = fsub double %"P_LAnkSag_x", %"PT_l_sole_back_left_x"
  %".919" = getelementptr inbounds double, double* %"params", i64 393
  %"dpt_l_sole_back_right_x" = load double, double* %".919"
  %".921" = fmul double %"W_LAnkSag_00", %"dpt_l_sole_back_right_x"
  %".922" = fadd double %"P_LAnkSag_x", %".921"
  %".923" = getelementptr inbounds double, double* %"params", i64 395
  %"dpt_l_sole_back_right_z" = load double, double* %".923"
  %".925" = fmul double %"W_LAnkSag_02", %"dpt_l_sole_back_right_z"
  %"PT_l_sole_back_right_x" = fadd double %".922", %".925"
  %".927" = getelementptr inbounds double, double* %"params", i64 394
  %"dpt_l_sole_back_right_y" = load double, double* %".927"
  %"PT_l_sole_back_right_y" = fadd double %"P_LKneeSag_y", %"dpt_l_sole_back_right_y"
  %".930" = fmul double %"W_LAnkSag_20", %"dpt_l_sole_back_right_x"
  %".931" = fadd double %"P_LAnkSag_z", %".930"
  %".932" = fmul double %"W_LAnkSag_22", %"dpt_l_sole_back_right_z"
  %"PT_l_sole_back_right_z" = fadd double %".931", %".932"
  %"WD_l_sole_back_right_x" = fmul double %"OM_LAnkSag_y", %"dpt_l_sole_back_right_z"
  %".935" = fsub double 0x8000000000000000, %"OM_LAnkSag_y"
  %"WD_l_sole_back_right_z" = fmul double %".935", %"dpt_l_sole_back_right_x"
  %".937" = fadd double %"V_LAnkSag_x", %"WD_l_sole_back_right_x"
  %".938" = fmul double %"W_LAnkSag_00", %".937"
  %".939" = fadd double %"V_LAnkSag_z", %"WD_l_sole_back_right_z"
  %".940" = fmul double %"W_LAnkSag_02", %".939"
  %"V_0_15" = fadd double %".938", %".940"
  %".942" = fadd double %"V_LAnkSag_x", %"WD_l_sole_back_right_x"
  %".943" = fmul double %"W_LAnkSag_20", %".942"
  %".944" = fadd double %"V_LAnkSag_z", %"WD_l_sole_back_right_z"
  %".945" = fmul double %"W_LAnkSag_22", %".944"
  %"V_2_15" = fadd double %".943", %".945"
  %".947" = fmul double %"OM_LAnkSag_y", %"WD_l_sole_back_right_z"
  %".948" = fadd double %"Ap_LAnkSag_x", %".947"
  %".949" = fmul double %"W_LAnkSag_00", %".948"
  %".950" = fmul double %"OM_LAnkSag_y", %"WD_l_sole_back_right_x"
  %".951" = fsub double %"Ap_LAnkSag_z", %".950"
  %".952" = fmul double %"W_LAnkSag_02", %".951"
  %"JdQd_0_15" = fadd double %".949", %".952"
  %".954" = fmul double %"OM_LAnkSag_y", %"WD_l_sole_back_right_z"
  %".955" = fadd double %"Ap_LAnkSag_x", %".954"
  %".956" = fmul double %"W_LAnkSag_20", %".955"
  %".957" = fmul double %"OM_LAnkSag_y", %"WD_l_sole_back_right_x"
  %".958" = fsub double %"Ap_LAnkSag_z", %".957"
  %".959" = fmul double %"W_LAnkSag_22", %".958"
  %"JdQd_2_15" = fadd double %".956", %".959"
  %"J_14_0_2" = fsub double %"PT_l_sole_back_right_z", %"q_FB_T3"
  %"J_14_2_2" = fsub double %"q_FB_T1", %"PT_l_sole_back_right_x"
  %"J_14_0_6" = fsub double %"PT_l_sole_back_right_z", %"q_FB_T3"
  %"J_14_2_6" = fsub double %"q_FB_T1", %"PT_l_sole_back_right_x"
  %"J_14_0_7" = fsub double %"PT_l_sole_back_right_z", %"P_LKneeSag_z"
  %"J_14_2_7" = fsub double %"P_LKneeSag_x", %"PT_l_sole_back_right_x"
  %"J_14_0_8" = fsub double %"PT_l_sole_back_right_z", %"P_LAnkSag_z"
  %"J_14_2_8" = fsub double %"P_LAnkSag_x", %"PT_l_sole_back_right_x"
  %".969" = getelementptr inbounds double, double* %"params", i64 398
  %"dpt_l_sole_z" = load double, double* %".969"
  %".971" = fmul double %"W_LAnkSag_02", %"dpt_l_sole_z"
  %"PT_l_sole_x" = fadd double %"P_LAnkSag_x", %".971"
  %".973" = fmul double %"W_LAnkSag_22", %"dpt_l_sole_z"
  %"PT_l_sole_z" = fadd double %"P_LAnkSag_z", %".973"
  %"WD_l_sole_x" = fmul double %"OM_LAnkSag_y", %"dpt_l_sole_z"
  %".976" = fmul double %"V_LAnkSag_z", %"W_LAnkSag_02"
  %".977" = fadd double %"V_LAnkSag_x", %"WD_l_sole_x"
  %".978" = fmul double %"W_LAnkSag_00", %".977"
  %"V_0_16" = fadd double %".976", %".978"
  %".980" = fmul double %"V_LAnkSag_z", %"W_LAnkSag_22"
  %".981" = fadd double %"V_LAnkSag_x", %"WD_l_sole_x"
  %".982" = fmul double %"W_LAnkSag_20", %".981"
  %"V_2_16" = fadd double %".980", %".982"
  %".984" = fmul double %"Ap_LAnkSag_x", %"W_LAnkSag_00"
  %".985" = fmul double %"OM_LAnkSag_y", %"WD_l_sole_x"
  %".986" = fsub double %"Ap_LAnkSag_z", %".985"
  %".987" = fmul double %"W_LAnkSag_02", %".986"
  %"JdQd_0_16" = fadd double %".984", %".987"
  %".989" = fmul double %"Ap_LAnkSag_x", %"W_LAnkSag_20"
  %".990" = fmul double %"OM_LAnkSag_y", %"WD_l_sole_x"
  %".991" = fsub double %"Ap_LAnkSag_z", %".990"
  %".992" = fmul double %"W_LAnkSag_22", %".991"
  %"JdQd_2_16" = fadd double %".989", %".992"
  %"J_15_0_2" = fsub double %"PT_l_sole_z", %"q_FB_T3"
  %"J_15_2_2" = fsub double %"q_FB_T1", %"PT_l_sole_x"
  %"J_15_0_6" = fsub double %"PT_l_sole_z", %"q_FB_T3"
  %"J_15_2_6" = fsub double %"q_FB_T1", %"PT_l_sole_x"
  %"J_15_0_7" = fsub double %"PT_l_sole_z", %"P_LKneeSag_z"
  %"J_15_2_7" = fsub double %"P_LKneeSag_x", %"PT_l_sole_x"
  %"J_15_0_8" = fsub double %"PT_l_sole_z", %"P_LAnkSag_z"
  %"J_15_2_8" = fsub double %"P_LAnkSag_x", %"PT_l_sole_x"
  %".1002" = getelementptr inbounds double, double* %"params", i64 401
  %"dpt_l_leg_ft_z" = load double, double* %".1002"
  %".1004" = fmul double %"W_LAnkSag_02", %"dpt_l_leg_ft_z"
  %"PT_l_leg_ft_x" = fadd double %"P_LAnkSag_x", %".1004"
  %".1006" = fmul double %"W_LAnkSag_22", %"dpt_l_leg_ft_z"
  %"PT_l_leg_ft_z" = fadd double %"P_LAnkSag_z", %".1006"
  %"WD_l_leg_ft_x" = fmul double %"OM_LAnkSag_y", %"dpt_l_leg_ft_z"
  %".1009" = fmul double %"V_LAnkSag_z", %"W_LAnkSag_02"
  %".1010" = fadd double %"V_LAnkSag_x", %"WD_l_leg_ft_x"
  %".1011" = fmul double %"W_LAnkSag_00", %".1010"
  %"V_0_17" = fadd double %".1009", %".1011"
  %".1013" = fmul double %"V_LAnkSag_z", %"W_LAnkSag_22"
  %".1014" = fadd double %"V_LAnkSag_x", %"WD_l_leg_ft_x"
  %".1015" = fmul double %"W_LAnkSag_20", %".1014"
  %"V_2_17" = fadd double %".1013", %".1015"
  %".1017" = fmul double %"Ap_LAnkSag_x", %"W_LAnkSag_00"
  %".1018" = fmul double %"OM_LAnkSag_y", %"WD_l_leg_ft_x"
  %".1019" = fsub double %"Ap_LAnkSag_z", %".1018"
  %".1020" = fmul double %"W_LAnkSag_02", %".1019"
  %"JdQd_0_17" = fadd double %".1017", %".1020"
  %".1022" = fmul double %"Ap_LAnkSag_x", %"W_LAnkSag_20"
  %".1023" = fmul double %"OM_LAnkSag_y", %"WD_l_leg_ft_x"
  %".1024" = fsub double %"Ap_LAnkSag_z", %".1023"
  %".1025" = fmul double %"W_LAnkSag_22", %".1024"
  %"JdQd_2_17" = fadd double %".1022", %".1025"
  %"J_16_0_2" = fsub double %"PT_l_leg_ft_z", %"q_FB_T3"
  %"J_16_2_2" = fsub double %"q_FB_T1", %"PT_l_leg_ft_x"
  %"J_16_0_6" = fsub double %"PT_l_leg_ft_z", %"q_FB_T3"
  %"J_16_2_6" = fsub double %"q_FB_T1", %"PT_l_leg_ft_x"
  %"J_16_0_7" = fsub double %"PT_l_leg_ft_z", %"P_LKneeSag_z"
  %"J_16_2_7" = fsub double %"P_LKneeSag_x", %"PT_l_leg_ft_x"
  %"J_16_0_8" = fsub double %"PT_l_leg_ft_z", %"P_LAnkSag_z"
  %"J_16_2_8" = fsub double %"P_LAnkSag_x", %"PT_l_leg_ft_x"
  %".1035" = fmul double %"V_LAnkSag_x", %"W_LAnkSag_00"
  %".1036" = fmul double %"V_LAnkSag_z", %"W_LAnkSag_02"
  %"V_0_18" = fadd double %".1035", %".1036"
  %".1038" = fmul double %"V_LAnkSag_x", %"W_LAnkSag_20"
  %".1039" = fmul double %"V_LAnkSag_z", %"W_LAnkSag_22"
  %"V_2_18" = fadd double %".1038", %".1039"
  %".1041" = fmul double %"Ap_LAnkSag_x", %"W_LAnkSag_00"
  %".1042" = fmul double %"Ap_LAnkSag_z", %"W_LAnkSag_02"
  %"JdQd_0_18" = fadd double %".1041", %".1042"
  %".1044" = fmul double %"Ap_LAnkSag_x", %"W_LAnkSag_20"
  %".1045" = fmul double %"Ap_LAnkSag_z", %"W_LAnkSag_22"
  %"JdQd_2_18" = fadd double %".1044", %".1045"
  %"J_17_0_2" = fsub double %"P_LAnkSag_z", %"q_FB_T3"
  %"J_17_2_2" = fsub double %"q_FB_T1", %"P_LAnkSag_x"
  %"J_17_0_6" = fsub double %"P_LAnkSag_z", %"q_FB_T3"
  %"J_17_2_6" = fsub double %"q_FB_T1", %"P_LAnkSag_x"
  %"J_17_0_7" = fsub double %"P_LAnkSag_z", %"P_LKneeSag_z"
  %"J_17_2_7" = fsub double %"P_LKneeSag_x", %"P_LAnkSag_x"
  %"PT_r_hip_y" = fadd double %"d_RHipMot_y", %"d_RThighUpLeg_y"
  %".1054" = fmul double %"V_RHipSag_x", %"W_RHipSag_00"
  %".1055" = fmul double %"V_RHipSag_z", %"W_RHipSag_02"
  %"V_0_19" = fadd double %".1054", %".1055"
  %".1057" = fmul double %"V_RHipSag_x", %"W_RHipSag_20"
  %".1058" = fmul double %"V_RHipSag_z", %"W_RHipSag_22"
  %"V_2_19" = fadd double %".1057", %".1058"
  %"PT_l_hip_y" = fadd double %"d_LHipMot_y", %"d_LThighUpLeg_y"
  %".1061" = fmul double %"V_LHipSag_x", %"W_LHipSag_00"
  %".1062" = fmul double %"V_LHipSag_z", %"W_LHipSag_02"
  %"V_0_20" = fadd double %".1061", %".1062"
  %".1064" = fmul double %"V_LHipSag_x", %"W_LHipSag_20"
  %".1065" = fmul double %"V_LHipSag_z", %"W_LHipSag_22"
  %"V_2_20" = fadd double %".1064", %".1065"
  %".1067" = fmul double %"C_FB_R2", %"V_FB_R2_x"
  %".1068" = fmul double %"S_FB_R2", %"V_FB_R2_z"
  %"V_0_21" = fadd double %".1067", %".1068"
  %".1070" = fmul double %"C_FB_R2", %"V_FB_R2_z"
  %".1071" = fmul double %"S_FB_R2", %"V_FB_R2_x"
  %"V_2_21" = fsub double %".1070", %".1071"
  %".1073" = getelementptr inbounds double, double* %"params", i64 312
  %"d_imu_link_x" = load double, double* %".1073"
  %".1075" = fmul double %"C_FB_R2", %"d_imu_link_x"
  %".1076" = fadd double %"q_FB_T1", %".1075"
  %".1077" = getelementptr inbounds double, double* %"params", i64 314
  %"d_imu_link_z" = load double, double* %".1077"
  %".1079" = fmul double %"S_FB_R2", %"d_imu_link_z"
  %"PT_imu_x" = fadd double %".1076", %".1079"
  %".1081" = fmul double %"C_FB_R2", %"d_imu_link_z"
  %".1082" = fadd double %"q_FB_T3", %".1081"
  %".1083" = fmul double %"S_FB_R2", %"d_imu_link_x"
  %"PT_imu_z" = fsub double %".1082", %".1083"
  %"WD_imu_x" = fmul double %"d_imu_link_z", %"qd_FB_R2"
  %".1086" = fsub double 0x8000000000000000, %"d_imu_link_x"
  %"WD_imu_z" = fmul double %".1086", %"qd_FB_R2"
  %".1088" = fadd double %"V_FB_R2_x", %"WD_imu_x"
  %".1089" = fmul double %"C_FB_R2", %".1088"
  %".1090" = fadd double %"V_FB_R2_z", %"WD_imu_z"
  %".1091" = fmul double %"S_FB_R2", %".1090"
  %"V_0_22" = fadd double %".1089", %".1091"
  %".1093" = fadd double %"V_FB_R2_z", %"WD_imu_z"
  %".1094" = fmul double %"C_FB_R2", %".1093"
  %".1095" = fadd double %"V_FB_R2_x", %"WD_imu_x"
  %".1096" = fmul double %"S_FB_R2", %".1095"
  %"V_2_22" = fsub double %".1094", %".1096"
  %".1098" = fmul double %"C_FB_R2", %"WD_imu_z"
  %".1099" = fmul double %".1098", %"qd_FB_R2"
  %".1100" = fmul double %"S_FB_R2", %"WD_imu_x"
  %".1101" = fmul double %".1100", %"qd_FB_R2"
  %"JdQd_0_19" = fsub double %".1099", %".1101"
  %".1103" = fsub double 0x8000000000000000, %"C_FB_R2"
  %".1104" = fmul double %".1103", %"WD_imu_x"
  %".1105" = fmul double %".1104", %"qd_FB_R2"
  %".1106" = fmul double %"S_FB_R2", %"WD_imu_z"
  %".1107" = fmul double %".1106", %"qd_FB_R2"
  %"JdQd_2_19" = fsub double %".1105", %".1107"
  %"J_21_0_2" = fsub double %"PT_imu_z", %"q_FB_T3"
  %"J_21_2_2" = fsub double %"q_FB_T1", %"PT_imu_x"
  %".1111" = getelementptr inbounds double, double* %"params", i64 169
  %"d_DWL_x" = load double, double* %".1111"
  %".1113" = getelementptr inbounds double, double* %"params", i64 417
  %"dpt_trunk_com_x" = load double, double* %".1113"
  %"d_trunk_com_x" = fadd double %"d_DWL_x", %"dpt_trunk_com_x"
  %".1116" = getelementptr inbounds double, double* %"params", i64 171
  %"d_DWL_z" = load double, double* %".1116"
  %".1118" = getelementptr inbounds double, double* %"params", i64 197
  %"d_DWYTorso_z" = load double, double* %".1118"
  %".1120" = fadd double %"d_DWL_z", %"d_DWYTorso_z"
  %".1121" = getelementptr inbounds double, double* %"params", i64 419
  %"dpt_trunk_com_z" = load double, double* %".1121"
  %"d_trunk_com_z" = fadd double %".1120", %"dpt_trunk_com_z"
  %".1124" = fmul double %"C_FB_R2", %"d_trunk_com_x"
  %".1125" = fadd double %"q_FB_T1", %".1124"
  %".1126" = fmul double %"S_FB_R2", %"d_trunk_com_z"
  %"PT_trunk_com_x" = fadd double %".1125", %".1126"
  %".1128" = fmul double %"C_FB_R2", %"d_trunk_com_z"
  %".1129" = fadd double %"q_FB_T3", %".1128"
  %".1130" = fmul double %"S_FB_R2", %"d_trunk_com_x"
  %"PT_trunk_com_z" = fsub double %".1129", %".1130"
  %"WD_trunk_com_x" = fmul double %"d_trunk_com_z", %"qd_FB_R2"
  %".1133" = fsub double 0x8000000000000000, %"d_trunk_com_x"
  %"WD_trunk_com_z" = fmul double %".1133", %"qd_FB_R2"
  %".1135" = fadd double %"V_FB_R2_x", %"WD_trunk_com_x"
  %".1136" = fmul double %"C_FB_R2", %".1135"
  %".1137" = fadd double %"V_FB_R2_z", %"WD_trunk_com_z"
  %".1138" = fmul double %"S_FB_R2", %".1137"
  %"V_0_23" = fadd double %".1136", %".1138"
  %".1140" = fadd double %"V_FB_R2_z", %"WD_trunk_com_z"
  %".1141" = fmul double %"C_FB_R2", %".1140"
  %".1142" = fadd double %"V_FB_R2_x", %"WD_trunk_com_x"
  %".1143" = fmul double %"S_FB_R2", %".1142"
  %"V_2_23" = fsub double %".1141", %".1143"
  %".1145" = fmul double %"C_FB_R2", %"WD_trunk_com_z"
  %".1146" = fmul double %".1145", %"qd_FB_R2"
  %".1147" = fmul double %"S_FB_R2", %"WD_trunk_com_x"
  %".1148" = fmul double %".1147", %"qd_FB_R2"
  %"JdQd_0_20" = fsub double %".1146", %".1148"
  %".1150" = fsub double 0x8000000000000000, %"C_FB_R2"
  %".1151" = fmul double %".1150", %"WD_trunk_com_x"
  %".1152" = fmul double %".1151", %"qd_FB_R2"
  %".1153" = fmul double %"S_FB_R2", %"WD_trunk_com_z"
  %".1154" = fmul double %".1153", %"qd_FB_R2"
  %"JdQd_2_20" = fsub double %".1152", %".1154"
  %"J_22_0_2" = fsub double %"PT_trunk_com_z", %"q_FB_T3"
  %"J_22_2_2" = fsub double %"q_FB_T1", %"PT_trunk_com_x"
  %".1158" = getelementptr inbounds double, double* %"params", i64 420
  %"dpt_r_neck_x" = load double, double* %".1158"
  %"d_r_neck_x" = fadd double %"d_DWL_x", %"dpt_r_neck_x"
  %".1161" = fadd double %"d_DWL_z", %"d_DWYTorso_z"
  %".1162" = getelementptr inbounds double, double* %"params", i64 422
  %"dpt_r_neck_z" = load double, double* %".1162"
  %"d_r_neck_z" = fadd double %".1161", %"dpt_r_neck_z"
  %".1165" = fmul double %"C_FB_R2", %"d_r_neck_x"
  %".1166" = fadd double %"q_FB_T1", %".1165"
  %".1167" = fmul double %"S_FB_R2", %"d_r_neck_z"
  %"PT_r_neck_x" = fadd double %".1166", %".1167"
  %".1169" = fmul double %"C_FB_R2", %"d_r_neck_z"
  %".1170" = fadd double %"q_FB_T3", %".1169"
  %".1171" = fmul double %"S_FB_R2", %"d_r_neck_x"
  %"PT_r_neck_z" = fsub double %".1170", %".1171"
  %"WD_r_neck_x" = fmul double %"d_r_neck_z", %"qd_FB_R2"
  %".1174" = fsub double 0x8000000000000000, %"d_r_neck_x"
  %"WD_r_neck_z" = fmul double %".1174", %"qd_FB_R2"
  %".1176" = fadd double %"V_FB_R2_x", %"WD_r_neck_x"
  %".1177" = fmul double %"C_FB_R2", %".1176"
  %".1178" = fadd double %"V_FB_R2_z", %"WD_r_neck_z"
  %".1179" = fmul double %"S_FB_R2", %".1178"
  %"V_0_24" = fadd double %".1177", %".1179"
  %".1181" = fadd double %"V_FB_R2_z", %"WD_r_neck_z"
  %".1182" = fmul double %"C_FB_R2", %".1181"
  %".1183" = fadd double %"V_FB_R2_x", %"WD_r_neck_x"
  %".1184" = fmul double %"S_FB_R2", %".1183"
  %"V_2_24" = fsub double %".1182", %".1184"
  %".1186" = fmul double %"C_FB_R2", %"WD_r_neck_z"
  %".1187" = fmul double %".1186", %"qd_FB_R2"
  %".1188" = fmul double %"S_FB_R2", %"WD_r_neck_x"
  %".1189" = fmul double %".1188", %"qd_FB_R2"
  %"JdQd_0_21" = fsub double %".1187", %".1189"
  %".1191" = fsub double 0x8000000000000000, %"C_FB_R2"
  %".1192" = fmul double %".1191", %"WD_r_neck_x"
  %".1193" = fmul double %".1192", %"qd_FB_R2"
  %".1194" = fmul double %"S_FB_R2", %"WD_r_neck_z"
  %".1195" = fmul double %".1194", %"qd_FB_R2"
  %"JdQd_2_21" = fsub double %".1193", %".1195"
  %"J_23_0_2" = fsub double %"PT_r_neck_z", %"q_FB_T3"
  %"J_23_2_2" = fsub double %"q_FB_T1", %"PT_r_neck_x"
  %".1199" = getelementptr inbounds double, double* %"params", i64 423
  %"dpt_l_neck_x" = load double, double* %".1199"
  %"d_l_neck_x" = fadd double %"d_DWL_x", %"dpt_l_neck_x"
  %".1202" = fadd double %"d_DWL_z", %"d_DWYTorso_z"
  %".1203" = getelementptr inbounds double, double* %"params", i64 425
  %"dpt_l_neck_z" = load double, double* %".1203"
  %"d_l_neck_z" = fadd double %".1202", %"dpt_l_neck_z"
  %".1206" = fmul double %"C_FB_R2", %"d_l_neck_x"
  %".1207" = fadd double %"q_FB_T1", %".1206"
  %".1208" = fmul double %"S_FB_R2", %"d_l_neck_z"
  %"PT_l_neck_x" = fadd double %".1207", %".1208"
  %".1210" = fmul double %"C_FB_R2", %"d_l_neck_z"
  %".1211" = fadd double %"q_FB_T3", %".1210"
  %".1212" = fmul double %"S_FB_R2", %"d_l_neck_x"
  %"PT_l_neck_z" = fsub double %".1211", %".1212"
  %"WD_l_neck_x" = fmul double %"d_l_neck_z", %"qd_FB_R2"
  %".1215" = fsub double 0x8000000000000000, %"d_l_neck_x"
  %"WD_l_neck_z" = fmul double %".1215", %"qd_FB_R2"
  %".1217" = fadd double %"V_FB_R2_x", %"WD_l_neck_x"
  %".1218" = fmul double %"C_FB_R2", %".1217"
  %".1219" = fadd double %"V_FB_R2_z", %"WD_l_neck_z"
  %".1220" = fmul double %"S_FB_R2", %".1219"
  %"V_0_25" = fadd double %".1218", %".1220"
  %".1222" = fadd double %"V_FB_R2_z", %"WD_l_neck_z"
  %".1223" = fmul double %"C_FB_R2", %".1222"
  %".1224" = fadd double %"V_FB_R2_x", %"WD_l_neck_x"
  %".1225" = fmul double %"S_FB_R2", %".1224"
  %"V_2_25" = fsub double %".1223", %".1225"
  %".1227" = fmul double %"C_FB_R2", %"WD_l_neck_z"
  %".1228" = fmul double %".1227", %"qd_FB_R2"
  %".1229" = fmul double %"S_FB_R2", %"WD_l_neck_x"
  %".1230" = fmul double %".1229", %"qd_FB_R2"
  %"JdQd_0_22" = fsub double %".1228", %".1230"
  %".1232" = fsub double 0x8000000000000000, %"C_FB_R2"
  %".1233" = fmul double %".1232", %"WD_l_neck_x"
  %".1234" = fmul double %".1233", %"qd_FB_R2"
  %".1235" = fmul double %"S_FB_R2", %"WD_l_neck_z"
  %".1236" = fmul double %".1235", %"qd_FB_R2"
  %"JdQd_2_22" = fsub double %".1234", %".1236"
  %"J_24_0_2" = fsub double %"PT_l_neck_z", %"q_FB_T3"
  %"J_24_2_2" = fsub double %"q_FB_T1", %"PT_l_neck_x"
  %".1240" = fsub double 0x8000000000000000, %"S_FB_R2"
  %".1241" = getelementptr inbounds double, double* %"params", i64 313
  %"d_imu_link_y" = load double, double* %".1241"
  %".1243" = fsub double 0x8000000000000000, %"S_FB_R2"
  %".1244" = getelementptr inbounds double, double* %"params", i64 418
  %"dpt_trunk_com_y" = load double, double* %".1244"
  %".1246" = fsub double 0x8000000000000000, %"S_FB_R2"
  %".1247" = getelementptr inbounds double, double* %"params", i64 421
  %"dpt_r_neck_y" = load double, double* %".1247"
  %".1249" = fsub double 0x8000000000000000, %"S_FB_R2"
  %".1250" = getelementptr inbounds double, double* %"params", i64 424
  %"dpt_l_neck_y" = load double, double* %".1250"
  %".1252" = fsub double 0x8000000000000000, %"S_FB_R2"
  %".1253" = getelementptr inbounds double, double* %"P", i64 0
  store double %"PT_r_heel_x", double* %".1253"
  %".1255" = getelementptr inbounds double, double* %"P", i64 1
  store double %"P_RKneeSag_y", double* %".1255"
  %".1257" = getelementptr inbounds double, double* %"P", i64 2
  store double %"PT_r_heel_z", double* %".1257"
  %".1259" = getelementptr inbounds double, double* %"V", i64 0
  store double %"V_0", double* %".1259"
  %".1261" = getelementptr inbounds double, double* %"V", i64 1
  store double              0x0, double* %".1261"
  %".1263" = getelementptr inbounds double, double* %"V", i64 2
  store double %"V_2", double* %".1263"
  %".1265" = getelementptr inbounds double, double* %"OM", i64 0
  store double              0x0, double* %".1265"
  %".1267" = getelementptr inbounds double, double* %"OM", i64 1
  store double %"OM_RAnkSag_y", double* %".1267"
  %".1269" = getelementptr inbounds double, double* %"OM", i64 2
  store double              0x0, double* %".1269"
  %".1271" = getelementptr inbounds double, double* %"R", i64 0
  store double %"W_RAnkSag_00", double* %".1271"
  %".1273" = getelementptr inbounds double, double* %"R", i64 1
  store double              0x0, double* %".1273"
  %".1275" = getelementptr inbounds double, double* %"R", i64 2
  store double %"W_RAnkSag_02", double* %".1275"
  %".1277" = getelementptr inbounds double, double* %"R", i64 3
  store double              0x0, double* %".1277"
  %".1279" = getelementptr inbounds double, double* %"R", i64 4
  store double 0x3ff0000000000000, double* %".1279"
  %".1281" = getelementptr inbounds double, double* %"R", i64 5
  store double              0x0, double* %".1281"
  %".1283" = getelementptr inbounds double, double* %"R", i64 6
  store double %"W_RAnkSag_20", double* %".1283"
  %".1285" = getelementptr inbounds double, double* %"R", i64 7
  store double              0x0, double* %".1285"
  %".1287" = getelementptr inbounds double, double* %"R", i64 8
  store double %"W_RAnkSag_22", double* %".1287"
  %".1289" = getelementptr inbounds double, double* %"JdQd", i64 0
  store double %"JdQd_0", double* %".1289"
  %".1291" = getelementptr inbounds double, double* %"JdQd", i64 1
  store double              0x0, double* %".1291"
  %".1293" = getelementptr inbounds double, double* %"JdQd", i64 2
  store double %"JdQd_2", double* %".1293"
  %".1295" = getelementptr inbounds double, double* %"JdQd", i64 3
  store double              0x0, double* %".1295"
  %".1297" = getelementptr inbounds double, double* %"JdQd", i64 4
  store double              0x0, double* %".1297"
  %".1299" = getelementptr inbounds double, double* %"JdQd", i64 5
  store double              0x0, double* %".1299"
  %".1301" = getelementptr inbounds double, double* %"J", i64 0
  store double 0x3ff0000000000000, double* %".1301"
  %".1303" = getelementptr inbounds double, double* %"J", i64 19
  store double 0x3ff0000000000000, double* %".1303"
  %".1305" = getelementptr inbounds double, double* %"J", i64 2
  store double %"J_0_0_2", double* %".1305"
  %".1307" = getelementptr inbounds double, double* %"J", i64 20
  store double %"J_0_2_2", double* %".1307"
  %".1309" = getelementptr inbounds double, double* %"J", i64 38
  store double 0x3ff0000000000000, double* %".1309"
  %".1311" = getelementptr inbounds double, double* %"J", i64 3
  store double %"J_0_0_3", double* %".1311"
  %".1313" = getelementptr inbounds double, double* %"J", i64 21
  store double %"J_0_2_3", double* %".1313"
  %".1315" = getelementptr inbounds double, double* %"J", i64 39
  store double 0x3ff0000000000000, double* %".1315"
  %".1317" = getelementptr inbounds double, double* %"J", i64 4
  store double %"J_0_0_4", double* %".1317"
  %".1319" = getelementptr inbounds double, double* %"J", i64 22
  store double %"J_0_2_4", double* %".1319"
  %".1321" = getelementptr inbounds double, double* %"J", i64 40
  store double 0x3ff0000000000000, double* %".1321"
  %".1323" = getelementptr inbounds double, double* %"J", i64 5
  store double %"J_0_0_5", double* %".1323"
  %".1325" = getelementptr inbounds double, double* %"J", i64 23
  store double %"J_0_2_5", double* %".1325"
  %".1327" = getelementptr inbounds double, double* %"J", i64 41
  store double 0x3ff0000000000000, double* %".1327"
  %".1329" = getelementptr inbounds double, double* %"P", i64 3
  store double %"PT_r_ball_x", double* %".1329"
  %".1331" = getelementptr inbounds double, double* %"P", i64 4
  store double %"P_RKneeSag_y", double* %".1331"
  %".1333" = getelementptr inbounds double, double* %"P", i64 5
  store double %"PT_r_ball_z", double* %".1333"
  %".1335" = getelementptr inbounds double, double* %"V", i64 3
  store double %"V_0_2", double* %".1335"
  %".1337" = getelementptr inbounds double, double* %"V", i64 4
  store double              0x0, double* %".1337"
  %".1339" = getelementptr inbounds double, double* %"V", i64 5
  store double %"V_2_2", double* %".1339"
  %".1341" = getelementptr inbounds double, double* %"OM", i64 3
  store double              0x0, double* %".1341"
  %".1343" = getelementptr inbounds double, double* %"OM", i64 4
  store double %"OM_RAnkSag_y", double* %".1343"
  %".1345" = getelementptr inbounds double, double* %"OM", i64 5
  store double              0x0, double* %".1345"
  %".1347" = getelementptr inbounds double, double* %"R", i64 9
  store double %"W_RAnkSag_00", double* %".1347"
  %".1349" = getelementptr inbounds double, double* %"R", i64 10
  store double              0x0, double* %".1349"
  %".1351" = getelementptr inbounds double, double* %"R", i64 11
  store double %"W_RAnkSag_02", double* %".1351"
  %".1353" = getelementptr inbounds double, double* %"R", i64 12
  store double              0x0, double* %".1353"
  %".1355" = getelementptr inbounds double, double* %"R", i64 13
  store double 0x3ff0000000000000, double* %".1355"
  %".1357" = getelementptr inbounds double, double* %"R", i64 14
  store double              0x0, double* %".1357"
  %".1359" = getelementptr inbounds double, double* %"R", i64 15
  store double %"W_RAnkSag_20", double* %".1359"
  %".1361" = getelementptr inbounds double, double* %"R", i64 16
  store double              0x0, double* %".1361"
  %".1363" = getelementptr inbounds double, double* %"R", i64 17
  store double %"W_RAnkSag_22", double* %".1363"
  %".1365" = getelementptr inbounds double, double* %"JdQd", i64 6
  store double %"JdQd_0_2", double* %".1365"
  %".1367" = getelementptr inbounds double, double* %"JdQd", i64 7
  store double              0x0, double* %".1367"
  %".1369" = getelementptr inbounds double, double* %"JdQd", i64 8
  store double %"JdQd_2_2", double* %".1369"
  %".1371" = getelementptr inbounds double, double* %"JdQd", i64 9
  store double              0x0, double* %".1371"
  %".1373" = getelementptr inbounds double, double* %"JdQd", i64 10
  store double              0x0, double* %".1373"
  %".1375" = getelementptr inbounds double, double* %"JdQd", i64 11
  store double              0x0, double* %".1375"
  %".1377" = getelementptr inbounds double, double* %"J", i64 54
  store double 0x3ff0000000000000, double* %".1377"
  %".1379" = getelementptr inbounds double, double* %"J", i64 73
  store double 0x3ff0000000000000, double* %".1379"
  %".1381" = getelementptr inbounds double, double* %"J", i64 56
  store double %"J_1_0_2", double* %".1381"
  %".1383" = getelementptr inbounds double, double* %"J", i64 74
  store double %"J_1_2_2", double* %".1383"
  %".1385" = getelementptr inbounds double, double* %"J", i64 92
  store double 0x3ff0000000000000, double* %".1385"
  %".1387" = getelementptr inbounds double, double* %"J", i64 57
  store double %"J_1_0_3", double* %".1387"
  %".1389" = getelementptr inbounds double, double* %"J", i64 75
  store double %"J_1_2_3", double* %".1389"
  %".1391" = getelementptr inbounds double, double* %"J", i64 93
  store double 0x3ff0000000000000, double* %".1391"
  %".1393" = getelementptr inbounds double, double* %"J", i64 58
  store double %"J_1_0_4", double* %".1393"
  %".1395" = getelementptr inbounds double, double* %"J", i64 76
  store double %"J_1_2_4", double* %".1395"
  %".1397" = getelementptr inbounds double, double* %"J", i64 94
  store double 0x3ff0000000000000, double* %".1397"
  %".1399" = getelementptr inbounds double, double* %"J", i64 59
  store double %"J_1_0_5", double* %".1399"
  %".1401" = getelementptr inbounds double, double* %"J", i64 77
  store double %"J_1_2_5", double* %".1401"
  %".1403" = getelementptr inbounds double, double* %"J", i64 95
  store double 0x3ff0000000000000, double* %".1403"
  %".1405" = getelementptr inbounds double, double* %"P", i64 6
  store double %"PT_r_sole_front_left_x", double* %".1405"
  %".1407" = getelementptr inbounds double, double* %"P", i64 7
  store double %"PT_r_sole_front_left_y", double* %".1407"
  %".1409" = getelementptr inbounds double, double* %"P", i64 8
  store double %"PT_r_sole_front_left_z", double* %".1409"
  %".1411" = getelementptr inbounds double, double* %"V", i64 6
  store double %"V_0_3", double* %".1411"
  %".1413" = getelementptr inbounds double, double* %"V", i64 7
  store double              0x0, double* %".1413"
  %".1415" = getelementptr inbounds double, double* %"V", i64 8
  store double %"V_2_3", double* %".1415"
  %".1417" = getelementptr inbounds double, double* %"OM", i64 6
  store double              0x0, double* %".1417"
  %".1419" = getelementptr inbounds double, double* %"OM", i64 7
  store double %"OM_RAnkSag_y", double* %".1419"
  %".1421" = getelementptr inbounds double, double* %"OM", i64 8
  store double              0x0, double* %".1421"
  %".1423" = getelementptr inbounds double, double* %"R", i64 18
  store double %"W_RAnkSag_00", double* %".1423"
  %".1425" = getelementptr inbounds double, double* %"R", i64 19
  store double              0x0, double* %".1425"
  %".1427" = getelementptr inbounds double, double* %"R", i64 20
  store double %"W_RAnkSag_02", double* %".1427"
  %".1429" = getelementptr inbounds double, double* %"R", i64 21
  store double              0x0, double* %".1429"
  %".1431" = getelementptr inbounds double, double* %"R", i64 22
  store double 0x3ff0000000000000, double* %".1431"
  %".1433" = getelementptr inbounds double, double* %"R", i64 23
  store double              0x0, double* %".1433"
  %".1435" = getelementptr inbounds double, double* %"R", i64 24
  store double %"W_RAnkSag_20", double* %".1435"
  %".1437" = getelementptr inbounds double, double* %"R", i64 25
  store double              0x0, double* %".1437"
  %".1439" = getelementptr inbounds double, double* %"R", i64 26
  store double %"W_RAnkSag_22", double* %".1439"
  %".1441" = getelementptr inbounds double, double* %"JdQd", i64 12
  store double %"JdQd_0_3", double* %".1441"
  %".1443" = getelementptr inbounds double, double* %"JdQd", i64 13
  store double              0x0, double* %".1443"
  %".1445" = getelementptr inbounds double, double* %"JdQd", i64 14
  store double %"JdQd_2_3", double* %".1445"
  %".1447" = getelementptr inbounds double, double* %"JdQd", i64 15
  store double              0x0, double* %".1447"
  %".1449" = getelementptr inbounds double, double* %"JdQd", i64 16
  store double              0x0, double* %".1449"
  %".1451" = getelementptr inbounds double, double* %"JdQd", i64 17
  store double              0x0, double* %".1451"
  %".1453" = getelementptr inbounds double, double* %"J", i64 108
  store double 0x3ff0000000000000, double* %".1453"
  %".1455" = getelementptr inbounds double, double* %"J", i64 127
  store double 0x3ff0000000000000, double* %".1455"
  %".1457" = getelementptr inbounds double, double* %"J", i64 110
  store double %"J_2_0_2", double* %".1457"
  %".1459" = getelementptr inbounds double, double* %"J", i64 128
  store double %"J_2_2_2", double* %".1459"
  %".1461" = getelementptr inbounds double, double* %"J", i64 146
  store double 0x3ff0000000000000, double* %".1461"
  %".1463" = getelementptr inbounds double, double* %"J", i64 111
  store double %"J_2_0_3", double* %".1463"
  %".1465" = getelementptr inbounds double, double* %"J", i64 129
  store double %"J_2_2_3", double* %".1465"
  %".1467" = getelementptr inbounds double, double* %"J", i64 147
  store double 0x3ff0000000000000, double* %".1467"
  %".1469" = getelementptr inbounds double, double* %"J", i64 112
  store double %"J_2_0_4", double* %".1469"
  %".1471" = getelementptr inbounds double, double* %"J", i64 130
  store double %"J_2_2_4", double* %".1471"
  %".1473" = getelementptr inbounds double, double* %"J", i64 148
  store double 0x3ff0000000000000, double* %".1473"
  %".1475" = getelementptr inbounds double, double* %"J", i64 113
  store double %"J_2_0_5", double* %".1475"
  %".1477" = getelementptr inbounds double, double* %"J", i64 131
  store double %"J_2_2_5", double* %".1477"
  %".1479" = getelementptr inbounds double, double* %"J", i64 149
  store double 0x3ff0000000000000, double* %".1479"
  %".1481" = getelementptr inbounds double, double* %"P", i64 9
  store double %"PT_r_sole_front_right_x", double* %".1481"
  %".1483" = getelementptr inbounds double, double* %"P", i64 10
  store double %"PT_r_sole_front_right_y", double* %".1483"
  %".1485" = getelementptr inbounds double, double* %"P", i64 11
  store double %"PT_r_sole_front_right_z", double* %".1485"
  %".1487" = getelementptr inbounds double, double* %"V", i64 9
  store double %"V_0_4", double* %".1487"
  %".1489" = getelementptr inbounds double, double* %"V", i64 10
  store double              0x0, double* %".1489"
  %".1491" = getelementptr inbounds double, double* %"V", i64 11
  store double %"V_2_4", double* %".1491"
  %".1493" = getelementptr inbounds double, double* %"OM", i64 9
  store double              0x0, double* %".1493"
  %".1495" = getelementptr inbounds double, double* %"OM", i64 10
  store double %"OM_RAnkSag_y", double* %".1495"
  %".1497" = getelementptr inbounds double, double* %"OM", i64 11
  store double              0x0, double* %".1497"
  %".1499" = getelementptr inbounds double, double* %"R", i64 27
  store double %"W_RAnkSag_00", double* %".1499"
  %".1501" = getelementptr inbounds double, double* %"R", i64 28
  store double              0x0, double* %".1501"
  %".1503" = getelementptr inbounds double, double* %"R", i64 29
  store double %"W_RAnkSag_02", double* %".1503"
  %".1505" = getelementptr inbounds double, double* %"R", i64 30
  store double              0x0, double* %".1505"
  %".1507" = getelementptr inbounds double, double* %"R", i64 31
  store double 0x3ff0000000000000, double* %".1507"
  %".1509" = getelementptr inbounds double, double* %"R", i64 32
  store double              0x0, double* %".1509"
  %".1511" = getelementptr inbounds double, double* %"R", i64 33
  store double %"W_RAnkSag_20", double* %".1511"
  %".1513" = getelementptr inbounds double, double* %"R", i64 34
  store double              0x0, double* %".1513"
  %".1515" = getelementptr inbounds double, double* %"R", i64 35
  store double %"W_RAnkSag_22", double* %".1515"
  %".1517" = getelementptr inbounds double, double* %"JdQd", i64 18
  store double %"JdQd_0_4", double* %".1517"
  %".1519" = getelementptr inbounds double, double* %"JdQd", i64 19
  store double              0x0, double* %".1519"
  %".1521" = getelementptr inbounds double, double* %"JdQd", i64 20
  store double %"JdQd_2_4", double* %".1521"
  %".1523" = getelementptr inbounds double, double* %"JdQd", i64 21
  store double              0x0, double* %".1523"
  %".1525" = getelementptr inbounds double, double* %"JdQd", i64 22
  store double              0x0, double* %".1525"
  %".1527" = getelementptr inbounds double, double* %"JdQd", i64 23
  store double              0x0, double* %".1527"
  %".1529" = getelementptr inbounds double, double* %"J", i64 162
  store double 0x3ff0000000000000, double* %".1529"
  %".1531" = getelementptr inbounds double, double* %"J", i64 181
  store double 0x3ff0000000000000, double* %".1531"
  %".1533" = getelementptr inbounds double, double* %"J", i64 164
  store double %"J_3_0_2", double* %".1533"
  %".1535" = getelementptr inbounds double, double* %"J", i64 182
  store double %"J_3_2_2", double* %".1535"
  %".1537" = getelementptr inbounds double, double* %"J", i64 200
  store double 0x3ff0000000000000, double* %".1537"
  %".1539" = getelementptr inbounds double, double* %"J", i64 165
  store double %"J_3_0_3", double* %".1539"
  %".1541" = getelementptr inbounds double, double* %"J", i64 183
  store double %"J_3_2_3", double* %".1541"
  %".1543" = getelementptr inbounds double, double* %"J", i64 201
  store double 0x3ff0000000000000, double* %".1543"
  %".1545" = getelementptr inbounds double, double* %"J", i64 166
  store double %"J_3_0_4", double* %".1545"
  %".1547" = getelementptr inbounds double, double* %"J", i64 184
  store double %"J_3_2_4", double* %".1547"
  %".1549" = getelementptr inbounds double, double* %"J", i64 202
  store double 0x3ff0000000000000, double* %".1549"
  %".1551" = getelementptr inbounds double, double* %"J", i64 167
  store double %"J_3_0_5", double* %".1551"
  %".1553" = getelementptr inbounds double, double* %"J", i64 185
  store double %"J_3_2_5", double* %".1553"
  %".1555" = getelementptr inbounds double, double* %"J", i64 203
  store double 0x3ff0000000000000, double* %".1555"
  %".1557" = getelementptr inbounds double, double* %"P", i64 12
  store double %"PT_r_sole_back_left_x", double* %".1557"
  %".1559" = getelementptr inbounds double, double* %"P", i64 13
  store double %"PT_r_sole_back_left_y", double* %".1559"
  %".1561" = getelementptr inbounds double, double* %"P", i64 14
  store double %"PT_r_sole_back_left_z", double* %".1561"
  %".1563" = getelementptr inbounds double, double* %"V", i64 12
  store double %"V_0_5", double* %".1563"
  %".1565" = getelementptr inbounds double, double* %"V", i64 13
  store double              0x0, double* %".1565"
  %".1567" = getelementptr inbounds double, double* %"V", i64 14
  store double %"V_2_5", double* %".1567"
  %".1569" = getelementptr inbounds double, double* %"OM", i64 12
  store double              0x0, double* %".1569"
  %".1571" = getelementptr inbounds double, double* %"OM", i64 13
  store double %"OM_RAnkSag_y", double* %".1571"
  %".1573" = getelementptr inbounds double, double* %"OM", i64 14
  store double              0x0, double* %".1573"
  %".1575" = getelementptr inbounds double, double* %"R", i64 36
  store double %"W_RAnkSag_00", double* %".1575"
  %".1577" = getelementptr inbounds double, double* %"R", i64 37
  store double              0x0, double* %".1577"
  %".1579" = getelementptr inbounds double, double* %"R", i64 38
  store double %"W_RAnkSag_02", double* %".1579"
  %".1581" = getelementptr inbounds double, double* %"R", i64 39
  store double              0x0, double* %".1581"
  %".1583" = getelementptr inbounds double, double* %"R", i64 40
  store double 0x3ff0000000000000, double* %".1583"
  %".1585" = getelementptr inbounds double, double* %"R", i64 41
  store double              0x0, double* %".1585"
  %".1587" = getelementptr inbounds double, double* %"R", i64 42
  store double %"W_RAnkSag_20", double* %".1587"
  %".1589" = getelementptr inbounds double, double* %"R", i64 43
  store double              0x0, double* %".1589"
  %".1591" = getelementptr inbounds double, double* %"R", i64 44
  store double %"W_RAnkSag_22", double* %".1591"
  %".1593" = getelementptr inbounds double, double* %"JdQd", i64 24
  store double %"JdQd_0_5", double* %".1593"
  %".1595" = getelementptr inbounds double, double* %"JdQd", i64 25
  store double              0x0, double* %".1595"
  %".1597" = getelementptr inbounds double, double* %"JdQd", i64 26
  store double %"JdQd_2_5", double* %".1597"
  %".1599" = getelementptr inbounds double, double* %"JdQd", i64 27
  store double              0x0, double* %".1599"
  %".1601" = getelementptr inbounds double, double* %"JdQd", i64 28
  store double              0x0, double* %".1601"
  %".1603" = getelementptr inbounds double, double* %"JdQd", i64 29
  store double              0x0, double* %".1603"
  %".1605" = getelementptr inbounds double, double* %"J", i64 216
  store double 0x3ff0000000000000, double* %".1605"
  %".1607" = getelementptr inbounds double, double* %"J", i64 235
  store double 0x3ff0000000000000, double* %".1607"
  %".1609" = getelementptr inbounds double, double* %"J", i64 218
  store double %"J_4_0_2", double* %".1609"
  %".1611" = getelementptr inbounds double, double* %"J", i64 236
  store double %"J_4_2_2", double* %".1611"
  %".1613" = getelementptr inbounds double, double* %"J", i64 254
  store double 0x3ff0000000000000, double* %".1613"
  %".1615" = getelementptr inbounds double, double* %"J", i64 219
  store double %"J_4_0_3", double* %".1615"
  %".1617" = getelementptr inbounds double, double* %"J", i64 237
  store double %"J_4_2_3", double* %".1617"
  %".1619" = getelementptr inbounds double, double* %"J", i64 255
  store double 0x3ff0000000000000, double* %".1619"
  %".1621" = getelementptr inbounds double, double* %"J", i64 220
  store double %"J_4_0_4", double* %".1621"
  %".1623" = getelementptr inbounds double, double* %"J", i64 238
  store double %"J_4_2_4", double* %".1623"
  %".1625" = getelementptr inbounds double, double* %"J", i64 256
  store double 0x3ff0000000000000, double* %".1625"
  %".1627" = getelementptr inbounds double, double* %"J", i64 221
  store double %"J_4_0_5", double* %".1627"
  %".1629" = getelementptr inbounds double, double* %"J", i64 239
  store double %"J_4_2_5", double* %".1629"
  %".1631" = getelementptr inbounds double, double* %"J", i64 257
  store double 0x3ff0000000000000, double* %".1631"
  %".1633" = getelementptr inbounds double, double* %"P", i64 15
  store double %"PT_r_sole_back_right_x", double* %".1633"
  %".1635" = getelementptr inbounds double, double* %"P", i64 16
  store double %"PT_r_sole_back_right_y", double* %".1635"
  %".1637" = getelementptr inbounds double, double* %"P", i64 17
  store double %"PT_r_sole_back_right_z", double* %".1637"
  %".1639" = getelementptr inbounds double, double* %"V", i64 15
  store double %"V_0_6", double* %".1639"
  %".1641" = getelementptr inbounds double, double* %"V", i64 16
  store double              0x0, double* %".1641"
  %".1643" = getelementptr inbounds double, double* %"V", i64 17
  store double %"V_2_6", double* %".1643"
  %".1645" = getelementptr inbounds double, double* %"OM", i64 15
  store double              0x0, double* %".1645"
  %".1647" = getelementptr inbounds double, double* %"OM", i64 16
  store double %"OM_RAnkSag_y", double* %".1647"
  %".1649" = getelementptr inbounds double, double* %"OM", i64 17
  store double              0x0, double* %".1649"
  %".1651" = getelementptr inbounds double, double* %"R", i64 45
  store double %"W_RAnkSag_00", double* %".1651"
  %".1653" = getelementptr inbounds double, double* %"R", i64 46
  store double              0x0, double* %".1653"
  %".1655" = getelementptr inbounds double, double* %"R", i64 47
  store double %"W_RAnkSag_02", double* %".1655"
  %".1657" = getelementptr inbounds double, double* %"R", i64 48
  store double              0x0, double* %".1657"
  %".1659" = getelementptr inbounds double, double* %"R", i64 49
  store double 0x3ff0000000000000, double* %".1659"
  %".1661" = getelementptr inbounds double, double* %"R", i64 50
  store double              0x0, double* %".1661"
  %".1663" = getelementptr inbounds double, double* %"R", i64 51
  store double %"W_RAnkSag_20", double* %".1663"
  %".1665" = getelementptr inbounds double, double* %"R", i64 52
  store double              0x0, double* %".1665"
  %".1667" = getelementptr inbounds double, double* %"R", i64 53
  store double %"W_RAnkSag_22", double* %".1667"
  %".1669" = getelementptr inbounds double, double* %"JdQd", i64 30
  store double %"JdQd_0_6", double* %".1669"
  %".1671" = getelementptr inbounds double, double* %"JdQd", i64 31
  store double              0x0, double* %".1671"
  %".1673" = getelementptr inbounds double, double* %"JdQd", i64 32
  store double %"JdQd_2_6", double* %".1673"
  %".1675" = getelementptr inbounds double, double* %"JdQd", i64 33
  store double              0x0, double* %".1675"
  %".1677" = getelementptr inbounds double, double* %"JdQd", i64 34
  store double              0x0, double* %".1677"
  %".1679" = getelementptr inbounds double, double* %"JdQd", i64 35
  store double              0x0, double* %".1679"
  %".1681" = getelementptr inbounds double, double* %"J", i64 270
  store double 0x3ff0000000000000, double* %".1681"
  %".1683" = getelementptr inbounds double, double* %"J", i64 289
  store double 0x3ff0000000000000, double* %".1683"
  %".1685" = getelementptr inbounds double, double* %"J", i64 272
  store double %"J_5_0_2", double* %".1685"
  %".1687" = getelementptr inbounds double, double* %"J", i64 290
  store double %"J_5_2_2", double* %".1687"
  %".1689" = getelementptr inbounds double, double* %"J", i64 308
  store double 0x3ff0000000000000, double* %".1689"
  %".1691" = getelementptr inbounds double, double* %"J", i64 273
  store double %"J_5_0_3", double* %".1691"
  %".1693" = getelementptr inbounds double, double* %"J", i64 291
  store double %"J_5_2_3", double* %".1693"
  %".1695" = getelementptr inbounds double, double* %"J", i64 309
  store double 0x3ff0000000000000, double* %".1695"
  %".1697" = getelementptr inbounds double, double* %"J", i64 274
  store double %"J_5_0_4", double* %".1697"
  %".1699" = getelementptr inbounds double, double* %"J", i64 292
  store double %"J_5_2_4", double* %".1699"
  %".1701" = getelementptr inbounds double, double* %"J", i64 310
  store double 0x3ff0000000000000, double* %".1701"
  %".1703" = getelementptr inbounds double, double* %"J", i64 275
  store double %"J_5_0_5", double* %".1703"
  %".1705" = getelementptr inbounds double, double* %"J", i64 293
  store double %"J_5_2_5", double* %".1705"
  %".1707" = getelementptr inbounds double, double* %"J", i64 311
  store double 0x3ff0000000000000, double* %".1707"
  %".1709" = getelementptr inbounds double, double* %"P", i64 18
  store double %"PT_r_sole_x", double* %".1709"
  %".1711" = getelementptr inbounds double, double* %"P", i64 19
  store double %"P_RKneeSag_y", double* %".1711"
  %".1713" = getelementptr inbounds double, double* %"P", i64 20
  store double %"PT_r_sole_z", double* %".1713"
  %".1715" = getelementptr inbounds double, double* %"V", i64 18
  store double %"V_0_7", double* %".1715"
  %".1717" = getelementptr inbounds double, double* %"V", i64 19
  store double              0x0, double* %".1717"
  %".1719" = getelementptr inbounds double, double* %"V", i64 20
  store double %"V_2_7", double* %".1719"
  %".1721" = getelementptr inbounds double, double* %"OM", i64 18
  store double              0x0, double* %".1721"
  %".1723" = getelementptr inbounds double, double* %"OM", i64 19
  store double %"OM_RAnkSag_y", double* %".1723"
  %".1725" = getelementptr inbounds double, double* %"OM", i64 20
  store double              0x0, double* %".1725"
  %".1727" = getelementptr inbounds double, double* %"R", i64 54
  store double %"W_RAnkSag_00", double* %".1727"
  %".1729" = getelementptr inbounds double, double* %"R", i64 55
  store double              0x0, double* %".1729"
  %".1731" = getelementptr inbounds double, double* %"R", i64 56
  store double %"W_RAnkSag_02", double* %".1731"
  %".1733" = getelementptr inbounds double, double* %"R", i64 57
  store double              0x0, double* %".1733"
  %".1735" = getelementptr inbounds double, double* %"R", i64 58
  store double 0x3ff0000000000000, double* %".1735"
  %".1737" = getelementptr inbounds double, double* %"R", i64 59
  store double              0x0, double* %".1737"
  %".1739" = getelementptr inbounds double, double* %"R", i64 60
  store double %"W_RAnkSag_20", double* %".1739"
  %".1741" = getelementptr inbounds double, double* %"R", i64 61
  store double              0x0, double* %".1741"
  %".1743" = getelementptr inbounds double, double* %"R", i64 62
  store double %"W_RAnkSag_22", double* %".1743"
  %".1745" = getelementptr inbounds double, double* %"JdQd", i64 36
  store double %"JdQd_0_7", double* %".1745"
  %".1747" = getelementptr inbounds double, double* %"JdQd", i64 37
  store double              0x0, double* %".1747"
  %".1749" = getelementptr inbounds double, double* %"JdQd", i64 38
  store double %"JdQd_2_7", double* %".1749"
  %".1751" = getelementptr inbounds double, double* %"JdQd", i64 39
  store double              0x0, double* %".1751"
  %".1753" = getelementptr inbounds double, double* %"JdQd", i64 40
  store double              0x0, double* %".1753"
  %".1755" = getelementptr inbounds double, double* %"JdQd", i64 41
  store double              0x0, double* %".1755"
  %".1757" = getelementptr inbounds double, double* %"J", i64 324
  store double 0x3ff0000000000000, double* %".1757"
  %".1759" = getelementptr inbounds double, double* %"J", i64 343
  store double 0x3ff0000000000000, double* %".1759"
  %".1761" = getelementptr inbounds double, double* %"J", i64 326
  store double %"J_6_0_2", double* %".1761"
  %".1763" = getelementptr inbounds double, double* %"J", i64 344
  store double %"J_6_2_2", double* %".1763"
  %".1765" = getelementptr inbounds double, double* %"J", i64 362
  store double 0x3ff0000000000000, double* %".1765"
  %".1767" = getelementptr inbounds double, double* %"J", i64 327
  store double %"J_6_0_3", double* %".1767"
  %".1769" = getelementptr inbounds double, double* %"J", i64 345
  store double %"J_6_2_3", double* %".1769"
  %".1771" = getelementptr inbounds double, double* %"J", i64 363
  store double 0x3ff0000000000000, double* %".1771"
  %".1773" = getelementptr inbounds double, double* %"J", i64 328
  store double %"J_6_0_4", double* %".1773"
  %".1775" = getelementptr inbounds double, double* %"J", i64 346
  store double %"J_6_2_4", double* %".1775"
  %".1777" = getelementptr inbounds double, double* %"J", i64 364
  store double 0x3ff0000000000000, double* %".1777"
  %".1779" = getelementptr inbounds double, double* %"J", i64 329
  store double %"J_6_0_5", double* %".1779"
  %".1781" = getelementptr inbounds double, double* %"J", i64 347
  store double %"J_6_2_5", double* %".1781"
  %".1783" = getelementptr inbounds double, double* %"J", i64 365
  store double 0x3ff0000000000000, double* %".1783"
  %".1785" = getelementptr inbounds double, double* %"P", i64 21
  store double %"PT_r_leg_ft_x", double* %".1785"
  %".1787" = getelementptr inbounds double, double* %"P", i64 22
  store double %"P_RKneeSag_y", double* %".1787"
  %".1789" = getelementptr inbounds double, double* %"P", i64 23
  store double %"PT_r_leg_ft_z", double* %".1789"
  %".1791" = getelementptr inbounds double, double* %"V", i64 21
  store double %"V_0_8", double* %".1791"
  %".1793" = getelementptr inbounds double, double* %"V", i64 22
  store double              0x0, double* %".1793"
  %".1795" = getelementptr inbounds double, double* %"V", i64 23
  store double %"V_2_8", double* %".1795"
  %".1797" = getelementptr inbounds double, double* %"OM", i64 21
  store double              0x0, double* %".1797"
  %".1799" = getelementptr inbounds double, double* %"OM", i64 22
  store double %"OM_RAnkSag_y", double* %".1799"
  %".1801" = getelementptr inbounds double, double* %"OM", i64 23
  store double              0x0, double* %".1801"
  %".1803" = getelementptr inbounds double, double* %"R", i64 63
  store double %"W_RAnkSag_00", double* %".1803"
  %".1805" = getelementptr inbounds double, double* %"R", i64 64
  store double              0x0, double* %".1805"
  %".1807" = getelementptr inbounds double, double* %"R", i64 65
  store double %"W_RAnkSag_02", double* %".1807"
  %".1809" = getelementptr inbounds double, double* %"R", i64 66
  store double              0x0, double* %".1809"
  %".1811" = getelementptr inbounds double, double* %"R", i64 67
  store double 0x3ff0000000000000, double* %".1811"
  %".1813" = getelementptr inbounds double, double* %"R", i64 68
  store double              0x0, double* %".1813"
  %".1815" = getelementptr inbounds double, double* %"R", i64 69
  store double %"W_RAnkSag_20", double* %".1815"
  %".1817" = getelementptr inbounds double, double* %"R", i64 70
  store double              0x0, double* %".1817"
  %".1819" = getelementptr inbounds double, double* %"R", i64 71
  store double %"W_RAnkSag_22", double* %".1819"
  %".1821" = getelementptr inbounds double, double* %"JdQd", i64 42
  store double %"JdQd_0_8", double* %".1821"
  %".1823" = getelementptr inbounds double, double* %"JdQd", i64 43
  store double              0x0, double* %".1823"
  %".1825" = getelementptr inbounds double, double* %"JdQd", i64 44
  store double %"JdQd_2_8", double* %".1825"
  %".1827" = getelementptr inbounds double, double* %"JdQd", i64 45
  store double              0x0, double* %".1827"
  %".1829" = getelementptr inbounds double, double* %"JdQd", i64 46
  store double              0x0, double* %".1829"
  %".1831" = getelementptr inbounds double, double* %"JdQd", i64 47
  store double              0x0, double* %".1831"
  %".1833" = getelementptr inbounds double, double* %"J", i64 378
  store double 0x3ff0000000000000, double* %".1833"
  %".1835" = getelementptr inbounds double, double* %"J", i64 397
  store double 0x3ff0000000000000, double* %".1835"
  %".1837" = getelementptr inbounds double, double* %"J", i64 380
  store double %"J_7_0_2", double* %".1837"
  %".1839" = getelementptr inbounds double, double* %"J", i64 398
  store double %"J_7_2_2", double* %".1839"
  %".1841" = getelementptr inbounds double, double* %"J", i64 416
  store double 0x3ff0000000000000, double* %".1841"
  %".1843" = getelementptr inbounds double, double* %"J", i64 381
  store double %"J_7_0_3", double* %".1843"
  %".1845" = getelementptr inbounds double, double* %"J", i64 399
  store double %"J_7_2_3", double* %".1845"
  %".1847" = getelementptr inbounds double, double* %"J", i64 417
  store double 0x3ff0000000000000, double* %".1847"
  %".1849" = getelementptr inbounds double, double* %"J", i64 382
  store double %"J_7_0_4", double* %".1849"
  %".1851" = getelementptr inbounds double, double* %"J", i64 400
  store double %"J_7_2_4", double* %".1851"
  %".1853" = getelementptr inbounds double, double* %"J", i64 418
  store double 0x3ff0000000000000, double* %".1853"
  %".1855" = getelementptr inbounds double, double* %"J", i64 383
  store double %"J_7_0_5", double* %".1855"
  %".1857" = getelementptr inbounds double, double* %"J", i64 401
  store double %"J_7_2_5", double* %".1857"
  %".1859" = getelementptr inbounds double, double* %"J", i64 419
  store double 0x3ff0000000000000, double* %".1859"
  %".1861" = getelementptr inbounds double, double* %"P", i64 24
  store double %"P_RAnkSag_x", double* %".1861"
  %".1863" = getelementptr inbounds double, double* %"P", i64 25
  store double %"P_RKneeSag_y", double* %".1863"
  %".1865" = getelementptr inbounds double, double* %"P", i64 26
  store double %"P_RAnkSag_z", double* %".1865"
  %".1867" = getelementptr inbounds double, double* %"V", i64 24
  store double %"V_0_9", double* %".1867"
  %".1869" = getelementptr inbounds double, double* %"V", i64 25
  store double              0x0, double* %".1869"
  %".1871" = getelementptr inbounds double, double* %"V", i64 26
  store double %"V_2_9", double* %".1871"
  %".1873" = getelementptr inbounds double, double* %"OM", i64 24
  store double              0x0, double* %".1873"
  %".1875" = getelementptr inbounds double, double* %"OM", i64 25
  store double %"OM_RAnkSag_y", double* %".1875"
  %".1877" = getelementptr inbounds double, double* %"OM", i64 26
  store double              0x0, double* %".1877"
  %".1879" = getelementptr inbounds double, double* %"R", i64 72
  store double %"W_RAnkSag_00", double* %".1879"
  %".1881" = getelementptr inbounds double, double* %"R", i64 73
  store double              0x0, double* %".1881"
  %".1883" = getelementptr inbounds double, double* %"R", i64 74
  store double %"W_RAnkSag_02", double* %".1883"
  %".1885" = getelementptr inbounds double, double* %"R", i64 75
  store double              0x0, double* %".1885"
  %".1887" = getelementptr inbounds double, double* %"R", i64 76
  store double 0x3ff0000000000000, double* %".1887"
  %".1889" = getelementptr inbounds double, double* %"R", i64 77
  store double              0x0, double* %".1889"
  %".1891" = getelementptr inbounds double, double* %"R", i64 78
  store double %"W_RAnkSag_20", double* %".1891"
  %".1893" = getelementptr inbounds double, double* %"R", i64 79
  store double              0x0, double* %".1893"
  %".1895" = getelementptr inbounds double, double* %"R", i64 80
  store double %"W_RAnkSag_22", double* %".1895"
  %".1897" = getelementptr inbounds double, double* %"JdQd", i64 48
  store double %"JdQd_0_9", double* %".1897"
  %".1899" = getelementptr inbounds double, double* %"JdQd", i64 49
  store double              0x0, double* %".1899"
  %".1901" = getelementptr inbounds double, double* %"JdQd", i64 50
  store double %"JdQd_2_9", double* %".1901"
  %".1903" = getelementptr inbounds double, double* %"JdQd", i64 51
  store double              0x0, double* %".1903"
  %".1905" = getelementptr inbounds double, double* %"JdQd", i64 52
  store double              0x0, double* %".1905"
  %".1907" = getelementptr inbounds double, double* %"JdQd", i64 53
  store double              0x0, double* %".1907"
  %".1909" = getelementptr inbounds double, double* %"J", i64 432
  store double 0x3ff0000000000000, double* %".1909"
  %".1911" = getelementptr inbounds double, double* %"J", i64 451
  store double 0x3ff0000000000000, double* %".1911"
  %".1913" = getelementptr inbounds double, double* %"J", i64 434
  store double %"J_8_0_2", double* %".1913"
  %".1915" = getelementptr inbounds double, double* %"J", i64 452
  store double %"J_8_2_2", double* %".1915"
  %".1917" = getelementptr inbounds double, double* %"J", i64 470
  store double 0x3ff0000000000000, double* %".1917"
  %".1919" = getelementptr inbounds double, double* %"J", i64 435
  store double %"J_8_0_3", double* %".1919"
  %".1921" = getelementptr inbounds double, double* %"J", i64 453
  store double %"J_8_2_3", double* %".1921"
  %".1923" = getelementptr inbounds double, double* %"J", i64 471
  store double 0x3ff0000000000000, double* %".1923"
  %".1925" = getelementptr inbounds double, double* %"J", i64 436
  store double %"J_8_0_4", double* %".1925"
  %".1927" = getelementptr inbounds double, double* %"J", i64 454
  store double %"J_8_2_4", double* %".1927"
  %".1929" = getelementptr inbounds double, double* %"J", i64 472
  store double 0x3ff0000000000000, double* %".1929"
  %".1931" = getelementptr inbounds double, double* %"J", i64 473
  store double 0x3ff0000000000000, double* %".1931"
  %".1933" = getelementptr inbounds double, double* %"P", i64 27
  store double %"PT_l_heel_x", double* %".1933"
  %".1935" = getelementptr inbounds double, double* %"P", i64 28
  store double %"P_LKneeSag_y", double* %".1935"
  %".1937" = getelementptr inbounds double, double* %"P", i64 29
  store double %"PT_l_heel_z", double* %".1937"
  %".1939" = getelementptr inbounds double, double* %"V", i64 27
  store double %"V_0_10", double* %".1939"
  %".1941" = getelementptr inbounds double, double* %"V", i64 28
  store double              0x0, double* %".1941"
  %".1943" = getelementptr inbounds double, double* %"V", i64 29
  store double %"V_2_10", double* %".1943"
  %".1945" = getelementptr inbounds double, double* %"OM", i64 27
  store double              0x0, double* %".1945"
  %".1947" = getelementptr inbounds double, double* %"OM", i64 28
  store double %"OM_LAnkSag_y", double* %".1947"
  %".1949" = getelementptr inbounds double, double* %"OM", i64 29
  store double              0x0, double* %".1949"
  %".1951" = getelementptr inbounds double, double* %"R", i64 81
  store double %"W_LAnkSag_00", double* %".1951"
  %".1953" = getelementptr inbounds double, double* %"R", i64 82
  store double              0x0, double* %".1953"
  %".1955" = getelementptr inbounds double, double* %"R", i64 83
  store double %"W_LAnkSag_02", double* %".1955"
  %".1957" = getelementptr inbounds double, double* %"R", i64 84
  store double              0x0, double* %".1957"
  %".1959" = getelementptr inbounds double, double* %"R", i64 85
  store double 0x3ff0000000000000, double* %".1959"
  %".1961" = getelementptr inbounds double, double* %"R", i64 86
  store double              0x0, double* %".1961"
  %".1963" = getelementptr inbounds double, double* %"R", i64 87
  store double %"W_LAnkSag_20", double* %".1963"
  %".1965" = getelementptr inbounds double, double* %"R", i64 88
  store double              0x0, double* %".1965"
  %".1967" = getelementptr inbounds double, double* %"R", i64 89
  store double %"W_LAnkSag_22", double* %".1967"
  %".1969" = getelementptr inbounds double, double* %"JdQd", i64 54
  store double %"JdQd_0_10", double* %".1969"
  %".1971" = getelementptr inbounds double, double* %"JdQd", i64 55
  store double              0x0, double* %".1971"
  %".1973" = getelementptr inbounds double, double* %"JdQd", i64 56
  store double %"JdQd_2_10", double* %".1973"
  %".1975" = getelementptr inbounds double, double* %"JdQd", i64 57
  store double              0x0, double* %".1975"
  %".1977" = getelementptr inbounds double, double* %"JdQd", i64 58
  store double              0x0, double* %".1977"
  %".1979" = getelementptr inbounds double, double* %"JdQd", i64 59
  store double              0x0, double* %".1979"
  %".1981" = getelementptr inbounds double, double* %"J", i64 486
  store double 0x3ff0000000000000, double* %".1981"
  %".1983" = getelementptr inbounds double, double* %"J", i64 505
  store double 0x3ff0000000000000, double* %".1983"
  %".1985" = getelementptr inbounds double, double* %"J", i64 488
  store double %"J_9_0_2", double* %".1985"
  %".1987" = getelementptr inbounds double, double* %"J", i64 506
  store double %"J_9_2_2", double* %".1987"
  %".1989" = getelementptr inbounds double, double* %"J", i64 524
  store double 0x3ff0000000000000, double* %".1989"
  %".1991" = getelementptr inbounds double, double* %"J", i64 492
  store double %"J_9_0_6", double* %".1991"
  %".1993" = getelementptr inbounds double, double* %"J", i64 510
  store double %"J_9_2_6", double* %".1993"
  %".1995" = getelementptr inbounds double, double* %"J", i64 528
  store double 0x3ff0000000000000, double* %".1995"
  %".1997" = getelementptr inbounds double, double* %"J", i64 493
  store double %"J_9_0_7", double* %".1997"
  %".1999" = getelementptr inbounds double, double* %"J", i64 511
  store double %"J_9_2_7", double* %".1999"
  %".2001" = getelementptr inbounds double, double* %"J", i64 529
  store double 0x3ff0000000000000, double* %".2001"
  %".2003" = getelementptr inbounds double, double* %"J", i64 494
  store double %"J_9_0_8", double* %".2003"
  %".2005" = getelementptr inbounds double, double* %"J", i64 512
  store double %"J_9_2_8", double* %".2005"
  %".2007" = getelementptr inbounds double, double* %"J", i64 530
  store double 0x3ff0000000000000, double* %".2007"
  %".2009" = getelementptr inbounds double, double* %"P", i64 30
  store double %"PT_l_ball_x", double* %".2009"
  %".2011" = getelementptr inbounds double, double* %"P", i64 31
  store double %"P_LKneeSag_y", double* %".2011"
  %".2013" = getelementptr inbounds double, double* %"P", i64 32
  store double %"PT_l_ball_z", double* %".2013"
  %".2015" = getelementptr inbounds double, double* %"V", i64 30
  store double %"V_0_11", double* %".2015"
  %".2017" = getelementptr inbounds double, double* %"V", i64 31
  store double              0x0, double* %".2017"
  %".2019" = getelementptr inbounds double, double* %"V", i64 32
  store double %"V_2_11", double* %".2019"
  %".2021" = getelementptr inbounds double, double* %"OM", i64 30
  store double              0x0, double* %".2021"
  %".2023" = getelementptr inbounds double, double* %"OM", i64 31
  store double %"OM_LAnkSag_y", double* %".2023"
  %".2025" = getelementptr inbounds double, double* %"OM", i64 32
  store double              0x0, double* %".2025"
  %".2027" = getelementptr inbounds double, double* %"R", i64 90
  store double %"W_LAnkSag_00", double* %".2027"
  %".2029" = getelementptr inbounds double, double* %"R", i64 91
  store double              0x0, double* %".2029"
  %".2031" = getelementptr inbounds double, double* %"R", i64 92
  store double %"W_LAnkSag_02", double* %".2031"
  %".2033" = getelementptr inbounds double, double* %"R", i64 93
  store double              0x0, double* %".2033"
  %".2035" = getelementptr inbounds double, double* %"R", i64 94
  store double 0x3ff0000000000000, double* %".2035"
  %".2037" = getelementptr inbounds double, double* %"R", i64 95
  store double              0x0, double* %".2037"
  %".2039" = getelementptr inbounds double, double* %"R", i64 96
  store double %"W_LAnkSag_20", double* %".2039"
  %".2041" = getelementptr inbounds double, double* %"R", i64 97
  store double              0x0, double* %".2041"
  %".2043" = getelementptr inbounds double, double* %"R", i64 98
  store double %"W_LAnkSag_22", double* %".2043"
  %".2045" = getelementptr inbounds double, double* %"JdQd", i64 60
  store double %"JdQd_0_11", double* %".2045"
  %".2047" = getelementptr inbounds double, double* %"JdQd", i64 61
  store double              0x0, double* %".2047"
  %".2049" = getelementptr inbounds double, double* %"JdQd", i64 62
  store double %"JdQd_2_11", double* %".2049"
  %".2051" = getelementptr inbounds double, double* %"JdQd", i64 63
  store double              0x0, double* %".2051"
  %".2053" = getelementptr inbounds double, double* %"JdQd", i64 64
  store double              0x0, double* %".2053"
  %".2055" = getelementptr inbounds double, double* %"JdQd", i64 65
  store double              0x0, double* %".2055"
  %".2057" = getelementptr inbounds double, double* %"J", i64 540
  store double 0x3ff0000000000000, double* %".2057"
  %".2059" = getelementptr inbounds double, double* %"J", i64 559
  store double 0x3ff0000000000000, double* %".2059"
  %".2061" = getelementptr inbounds double, double* %"J", i64 542
  store double %"J_10_0_2", double* %".2061"
  %".2063" = getelementptr inbounds double, double* %"J", i64 560
  store double %"J_10_2_2", double* %".2063"
  %".2065" = getelementptr inbounds double, double* %"J", i64 578
  store double 0x3ff0000000000000, double* %".2065"
  %".2067" = getelementptr inbounds double, double* %"J", i64 546
  store double %"J_10_0_6", double* %".2067"
  %".2069" = getelementptr inbounds double, double* %"J", i64 564
  store double %"J_10_2_6", double* %".2069"
  %".2071" = getelementptr inbounds double, double* %"J", i64 582
  store double 0x3ff0000000000000, double* %".2071"
  %".2073" = getelementptr inbounds double, double* %"J", i64 547
  store double %"J_10_0_7", double* %".2073"
  %".2075" = getelementptr inbounds double, double* %"J", i64 565
  store double %"J_10_2_7", double* %".2075"
  %".2077" = getelementptr inbounds double, double* %"J", i64 583
  store double 0x3ff0000000000000, double* %".2077"
  %".2079" = getelementptr inbounds double, double* %"J", i64 548
  store double %"J_10_0_8", double* %".2079"
  %".2081" = getelementptr inbounds double, double* %"J", i64 566
  store double %"J_10_2_8", double* %".2081"
  %".2083" = getelementptr inbounds double, double* %"J", i64 584
  store double 0x3ff0000000000000, double* %".2083"
  %".2085" = getelementptr inbounds double, double* %"P", i64 33
  store double %"PT_l_sole_front_left_x", double* %".2085"
  %".2087" = getelementptr inbounds double, double* %"P", i64 34
  store double %"PT_l_sole_front_left_y", double* %".2087"
  %".2089" = getelementptr inbounds double, double* %"P", i64 35
  store double %"PT_l_sole_front_left_z", double* %".2089"
  %".2091" = getelementptr inbounds double, double* %"V", i64 33
  store double %"V_0_12", double* %".2091"
  %".2093" = getelementptr inbounds double, double* %"V", i64 34
  store double              0x0, double* %".2093"
  %".2095" = getelementptr inbounds double, double* %"V", i64 35
  store double %"V_2_12", double* %".2095"
  %".2097" = getelementptr inbounds double, double* %"OM", i64 33
  store double              0x0, double* %".2097"
  %".2099" = getelementptr inbounds double, double* %"OM", i64 34
  store double %"OM_LAnkSag_y", double* %".2099"
  %".2101" = getelementptr inbounds double, double* %"OM", i64 35
  store double              0x0, double* %".2101"
  %".2103" = getelementptr inbounds double, double* %"R", i64 99
  store double %"W_LAnkSag_00", double* %".2103"
  %".2105" = getelementptr inbounds double, double* %"R", i64 100
  store double              0x0, double* %".2105"
  %".2107" = getelementptr inbounds double, double* %"R", i64 101
  store double %"W_LAnkSag_02", double* %".2107"
  %".2109" = getelementptr inbounds double, double* %"R", i64 102
  store double              0x0, double* %".2109"
  %".2111" = getelementptr inbounds double, double* %"R", i64 103
  store double 0x3ff0000000000000, double* %".2111"
  %".2113" = getelementptr inbounds double, double* %"R", i64 104
  store double              0x0, double* %".2113"
  %".2115" = getelementptr inbounds double, double* %"R", i64 105
  store double %"W_LAnkSag_20", double* %".2115"
  %".2117" = getelementptr inbounds double, double* %"R", i64 106
  store double              0x0, double* %".2117"
  %".2119" = getelementptr inbounds double, double* %"R", i64 107
  store double %"W_LAnkSag_22", double* %".2119"
  %".2121" = getelementptr inbounds double, double* %"JdQd", i64 66
  store double %"JdQd_0_12", double* %".2121"
  %".2123" = getelementptr inbounds double, double* %"JdQd", i64 67
  store double              0x0, double* %".2123"
  %".2125" = getelementptr inbounds double, double* %"JdQd", i64 68
  store double %"JdQd_2_12", double* %".2125"
  %".2127" = getelementptr inbounds double, double* %"JdQd", i64 69
  store double              0x0, double* %".2127"
  %".2129" = getelementptr inbounds double, double* %"JdQd", i64 70
  store double              0x0, double* %".2129"
  %".2131" = getelementptr inbounds double, double* %"JdQd", i64 71
  store double              0x0, double* %".2131"
  %".2133" = getelementptr inbounds double, double* %"J", i64 594
  store double 0x3ff0000000000000, double* %".2133"
  %".2135" = getelementptr inbounds double, double* %"J", i64 613
  store double 0x3ff0000000000000, double* %".2135"
  %".2137" = getelementptr inbounds double, double* %"J", i64 596
  store double %"J_11_0_2", double* %".2137"
  %".2139" = getelementptr inbounds double, double* %"J", i64 614
  store double %"J_11_2_2", double* %".2139"
  %".2141" = getelementptr inbounds double, double* %"J", i64 632
  store double 0x3ff0000000000000, double* %".2141"
  %".2143" = getelementptr inbounds double, double* %"J", i64 600
  store double %"J_11_0_6", double* %".2143"
  %".2145" = getelementptr inbounds double, double* %"J", i64 618
  store double %"J_11_2_6", double* %".2145"
  %".2147" = getelementptr inbounds double, double* %"J", i64 636
  store double 0x3ff0000000000000, double* %".2147"
  %".2149" = getelementptr inbounds double, double* %"J", i64 601
  store double %"J_11_0_7", double* %".2149"
  %".2151" = getelementptr inbounds double, double* %"J", i64 619
  store double %"J_11_2_7", double* %".2151"
  %".2153" = getelementptr inbounds double, double* %"J", i64 637
  store double 0x3ff0000000000000, double* %".2153"
  %".2155" = getelementptr inbounds double, double* %"J", i64 602
  store double %"J_11_0_8", double* %".2155"
  %".2157" = getelementptr inbounds double, double* %"J", i64 620
  store double %"J_11_2_8", double* %".2157"
  %".2159" = getelementptr inbounds double, double* %"J", i64 638
  store double 0x3ff0000000000000, double* %".2159"
  %".2161" = getelementptr inbounds double, double* %"P", i64 36
  store double %"PT_l_sole_front_right_x", double* %".2161"
  %".2163" = getelementptr inbounds double, double* %"P", i64 37
  store double %"PT_l_sole_front_right_y", double* %".2163"
  %".2165" = getelementptr inbounds double, double* %"P", i64 38
  store double %"PT_l_sole_front_right_z", double* %".2165"
  %".2167" = getelementptr inbounds double, double* %"V", i64 36
  store double %"V_0_13", double* %".2167"
  %".2169" = getelementptr inbounds double, double* %"V", i64 37
  store double              0x0, double* %".2169"
  %".2171" = getelementptr inbounds double, double* %"V", i64 38
  store double %"V_2_13", double* %".2171"
  %".2173" = getelementptr inbounds double, double* %"OM", i64 36
  store double              0x0, double* %".2173"
  %".2175" = getelementptr inbounds double, double* %"OM", i64 37
  store double %"OM_LAnkSag_y", double* %".2175"
  %".2177" = getelementptr inbounds double, double* %"OM", i64 38
  store double              0x0, double* %".2177"
  %".2179" = getelementptr inbounds double, double* %"R", i64 108
  store double %"W_LAnkSag_00", double* %".2179"
  %".2181" = getelementptr inbounds double, double* %"R", i64 109
  store double              0x0, double* %".2181"
  %".2183" = getelementptr inbounds double, double* %"R", i64 110
  store double %"W_LAnkSag_02", double* %".2183"
  %".2185" = getelementptr inbounds double, double* %"R", i64 111
  store double              0x0, double* %".2185"
  %".2187" = getelementptr inbounds double, double* %"R", i64 112
  store double 0x3ff0000000000000, double* %".2187"
  %".2189" = getelementptr inbounds double, double* %"R", i64 113
  store double              0x0, double* %".2189"
  %".2191" = getelementptr inbounds double, double* %"R", i64 114
  store double %"W_LAnkSag_20", double* %".2191"
  %".2193" = getelementptr inbounds double, double* %"R", i64 115
  store double              0x0, double* %".2193"
  %".2195" = getelementptr inbounds double, double* %"R", i64 116
  store double %"W_LAnkSag_22", double* %".2195"
  %".2197" = getelementptr inbounds double, double* %"JdQd", i64 72
  store double %"JdQd_0_13", double* %".2197"
  %".2199" = getelementptr inbounds double, double* %"JdQd", i64 73
  store double              0x0, double* %".2199"
  %".2201" = getelementptr inbounds double, double* %"JdQd", i64 74
  store double %"JdQd_2_13", double* %".2201"
  %".2203" = getelementptr inbounds double, double* %"JdQd", i64 75
  store double              0x0, double* %".2203"
  %".2205" = getelementptr inbounds double, double* %"JdQd", i64 76
  store double              0x0, double* %".2205"
  %".2207" = getelementptr inbounds double, double* %"JdQd", i64 77
  store double              0x0, double* %".2207"
  %".2209" = getelementptr inbounds double, double* %"J", i64 648
  store double 0x3ff0000000000000, double* %".2209"
  %".2211" = getelementptr inbounds double, double* %"J", i64 667
  store double 0x3ff0000000000000, double* %".2211"
  %".2213" = getelementptr inbounds double, double* %"J", i64 650
  store double %"J_12_0_2", double* %".2213"
  %".2215" = getelementptr inbounds double, double* %"J", i64 668
  store double %"J_12_2_2", double* %".2215"
  %".2217" = getelementptr inbounds double, double* %"J", i64 686
  store double 0x3ff0000000000000, double* %".2217"
  %".2219" = getelementptr inbounds double, double* %"J", i64 654
  store double %"J_12_0_6", double* %".2219"
  %".2221" = getelementptr inbounds double, double* %"J", i64 672
  store double %"J_12_2_6", double* %".2221"
  %".2223" = getelementptr inbounds double, double* %"J", i64 690
  store double 0x3ff0000000000000, double* %".2223"
  %".2225" = getelementptr inbounds double, double* %"J", i64 655
  store double %"J_12_0_7", double* %".2225"
  %".2227" = getelementptr inbounds double, double* %"J", i64 673
  store double %"J_12_2_7", double* %".2227"
  %".2229" = getelementptr inbounds double, double* %"J", i64 691
  store double 0x3ff0000000000000, double* %".2229"
  %".2231" = getelementptr inbounds double, double* %"J", i64 656
  store double %"J_12_0_8", double* %".2231"
  %".2233" = getelementptr inbounds double, double* %"J", i64 674
  store double %"J_12_2_8", double* %".2233"
  %".2235" = getelementptr inbounds double, double* %"J", i64 692
  store double 0x3ff0000000000000, double* %".2235"
  %".2237" = getelementptr inbounds double, double* %"P", i64 39
  store double %"PT_l_sole_back_left_x", double* %".2237"
  %".2239" = getelementptr inbounds double, double* %"P", i64 40
  store double %"PT_l_sole_back_left_y", double* %".2239"
  %".2241" = getelementptr inbounds double, double* %"P", i64 41
  store double %"PT_l_sole_back_left_z", double* %".2241"
  %".2243" = getelementptr inbounds double, double* %"V", i64 39
  store double %"V_0_14", double* %".2243"
  %".2245" = getelementptr inbounds double, double* %"V", i64 40
  store double              0x0, double* %".2245"
  %".2247" = getelementptr inbounds double, double* %"V", i64 41
  store double %"V_2_14", double* %".2247"
  %".2249" = getelementptr inbounds double, double* %"OM", i64 39
  store double              0x0, double* %".2249"
  %".2251" = getelementptr inbounds double, double* %"OM", i64 40
  store double %"OM_LAnkSag_y", double* %".2251"
  %".2253" = getelementptr inbounds double, double* %"OM", i64 41
  store double              0x0, double* %".2253"
  %".2255" = getelementptr inbounds double, double* %"R", i64 117
  store double %"W_LAnkSag_00", double* %".2255"
  %".2257" = getelementptr inbounds double, double* %"R", i64 118
  store double              0x0, double* %".2257"
  %".2259" = getelementptr inbounds double, double* %"R", i64 119
  store double %"W_LAnkSag_02", double* %".2259"
  %".2261" = getelementptr inbounds double, double* %"R", i64 120
  store double              0x0, double* %".2261"
  %".2263" = getelementptr inbounds double, double* %"R", i64 121
  store double 0x3ff0000000000000, double* %".2263"
  %".2265" = getelementptr inbounds double, double* %"R", i64 122
  store double              0x0, double* %".2265"
  %".2267" = getelementptr inbounds double, double* %"R", i64 123
  store double %"W_LAnkSag_20", double* %".2267"
  %".2269" = getelementptr inbounds double, double* %"R", i64 124
  store double              0x0, double* %".2269"
  %".2271" = getelementptr inbounds double, double* %"R", i64 125
  store double %"W_LAnkSag_22", double* %".2271"
  %".2273" = getelementptr inbounds double, double* %"JdQd", i64 78
  store double %"JdQd_0_14", double* %".2273"
  %".2275" = getelementptr inbounds double, double* %"JdQd", i64 79
  store double              0x0, double* %".2275"
  %".2277" = getelementptr inbounds double, double* %"JdQd", i64 80
  store double %"JdQd_2_14", double* %".2277"
  %".2279" = getelementptr inbounds double, double* %"JdQd", i64 81
  store double              0x0, double* %".2279"
  %".2281" = getelementptr inbounds double, double* %"JdQd", i64 82
  store double              0x0, double* %".2281"
  %".2283" = getelementptr inbounds double, double* %"JdQd", i64 83
  store double              0x0, double* %".2283"
  %".2285" = getelementptr inbounds double, double* %"J", i64 702
  store double 0x3ff0000000000000, double* %".2285"
  %".2287" = getelementptr inbounds double, double* %"J", i64 721
  store double 0x3ff0000000000000, double* %".2287"
  %".2289" = getelementptr inbounds double, double* %"J", i64 704
  store double %"J_13_0_2", double* %".2289"
  %".2291" = getelementptr inbounds double, double* %"J", i64 722
  store double %"J_13_2_2", double* %".2291"
  %".2293" = getelementptr inbounds double, double* %"J", i64 740
  store double 0x3ff0000000000000, double* %".2293"
  %".2295" = getelementptr inbounds double, double* %"J", i64 708
  store double %"J_13_0_6", double* %".2295"
  %".2297" = getelementptr inbounds double, double* %"J", i64 726
  store double %"J_13_2_6", double* %".2297"
  %".2299" = getelementptr inbounds double, double* %"J", i64 744
  store double 0x3ff0000000000000, double* %".2299"
  %".2301" = getelementptr inbounds double, double* %"J", i64 709
  store double %"J_13_0_7", double* %".2301"
  %".2303" = getelementptr inbounds double, double* %"J", i64 727
  store double %"J_13_2_7", double* %".2303"
  %".2305" = getelementptr inbounds double, double* %"J", i64 745
  store double 0x3ff0000000000000, double* %".2305"
  %".2307" = getelementptr inbounds double, double* %"J", i64 710
  store double %"J_13_0_8", double* %".2307"
  %".2309" = getelementptr inbounds double, double* %"J", i64 728
  store double %"J_13_2_8", double* %".2309"
  %".2311" = getelementptr inbounds double, double* %"J", i64 746
  store double 0x3ff0000000000000, double* %".2311"
  %".2313" = getelementptr inbounds double, double* %"P", i64 42
  store double %"PT_l_sole_back_right_x", double* %".2313"
  %".2315" = getelementptr inbounds double, double* %"P", i64 43
  store double %"PT_l_sole_back_right_y", double* %".2315"
  %".2317" = getelementptr inbounds double, double* %"P", i64 44
  store double %"PT_l_sole_back_right_z", double* %".2317"
  %".2319" = getelementptr inbounds double, double* %"V", i64 42
  store double %"V_0_15", double* %".2319"
  %".2321" = getelementptr inbounds double, double* %"V", i64 43
  store double              0x0, double* %".2321"
  %".2323" = getelementptr inbounds double, double* %"V", i64 44
  store double %"V_2_15", double* %".2323"
  %".2325" = getelementptr inbounds double, double* %"OM", i64 42
  store double              0x0, double* %".2325"
  %".2327" = getelementptr inbounds double, double* %"OM", i64 43
  store double %"OM_LAnkSag_y", double* %".2327"
  %".2329" = getelementptr inbounds double, double* %"OM", i64 44
  store double              0x0, double* %".2329"
  %".2331" = getelementptr inbounds double, double* %"R", i64 126
  store double %"W_LAnkSag_00", double* %".2331"
  %".2333" = getelementptr inbounds double, double* %"R", i64 127
  store double              0x0, double* %".2333"
  %".2335" = getelementptr inbounds double, double* %"R", i64 128
  store double %"W_LAnkSag_02", double* %".2335"
  %".2337" = getelementptr inbounds double, double* %"R", i64 129
  store double              0x0, double* %".2337"
  %".2339" = getelementptr inbounds double, double* %"R", i64 130
  store double 0x3ff0000000000000, double* %".2339"
  %".2341" = getelementptr inbounds double, double* %"R", i64 131
  store double              0x0, double* %".2341"
  %".2343" = getelementptr inbounds double, double* %"R", i64 132
  store double %"W_LAnkSag_20", double* %".2343"
  %".2345" = getelementptr inbounds double, double* %"R", i64 133
  store double              0x0, double* %".2345"
  %".2347" = getelementptr inbounds double, double* %"R", i64 134
  store double %"W_LAnkSag_22", double* %".2347"
  %".2349" = getelementptr inbounds double, double* %"JdQd", i64 84
  store double %"JdQd_0_15", double* %".2349"
  %".2351" = getelementptr inbounds double, double* %"JdQd", i64 85
  store double              0x0, double* %".2351"
  %".2353" = getelementptr inbounds double, double* %"JdQd", i64 86
  store double %"JdQd_2_15", double* %".2353"
  %".2355" = getelementptr inbounds double, double* %"JdQd", i64 87
  store double              0x0, double* %".2355"
  %".2357" = getelementptr inbounds double, double* %"JdQd", i64 88
  store double              0x0, double* %".2357"
  %".2359" = getelementptr inbounds double, double* %"JdQd", i64 89
  store double              0x0, double* %".2359"
  %".2361" = getelementptr inbounds double, double* %"J", i64 756
  store double 0x3ff0000000000000, double* %".2361"
  %".2363" = getelementptr inbounds double, double* %"J", i64 775
  store double 0x3ff0000000000000, double* %".2363"
  %".2365" = getelementptr inbounds double, double* %"J", i64 758
  store double %"J_14_0_2", double* %".2365"
  %".2367" = getelementptr inbounds double, double* %"J", i64 776
  store double %"J_14_2_2", double* %".2367"
  %".2369" = getelementptr inbounds double, double* %"J", i64 794
  store double 0x3ff0000000000000, double* %".2369"
  %".2371" = getelementptr inbounds double, double* %"J", i64 762
  store double %"J_14_0_6", double* %".2371"
  %".2373" = getelementptr inbounds double, double* %"J", i64 780
  store double %"J_14_2_6", double* %".2373"
  %".2375" = getelementptr inbounds double, double* %"J", i64 798
  store double 0x3ff0000000000000, double* %".2375"
  %".2377" = getelementptr inbounds double, double* %"J", i64 763
  store double %"J_14_0_7", double* %".2377"
  %".2379" = getelementptr inbounds double, double* %"J", i64 781
  store double %"J_14_2_7", double* %".2379"
  %".2381" = getelementptr inbounds double, double* %"J", i64 799
  store double 0x3ff0000000000000, double* %".2381"
  %".2383" = getelementptr inbounds double, double* %"J", i64 764
  store double %"J_14_0_8", double* %".2383"
  %".2385" = getelementptr inbounds double, double* %"J", i64 782
  store double %"J_14_2_8", double* %".2385"
  %".2387" = getelementptr inbounds double, double* %"J", i64 800
  store double 0x3ff0000000000000, double* %".2387"
  %".2389" = getelementptr inbounds double, double* %"P", i64 45
  store double %"PT_l_sole_x", double* %".2389"
  %".2391" = getelementptr inbounds double, double* %"P", i64 46
  store double %"P_LKneeSag_y", double* %".2391"
  %".2393" = getelementptr inbounds double, double* %"P", i64 47
  store double %"PT_l_sole_z", double* %".2393"
  %".2395" = getelementptr inbounds double, double* %"V", i64 45
  store double %"V_0_16", double* %".2395"
  %".2397" = getelementptr inbounds double, double* %"V", i64 46
  store double              0x0, double* %".2397"
  %".2399" = getelementptr inbounds double, double* %"V", i64 47
  store double %"V_2_16", double* %".2399"
  %".2401" = getelementptr inbounds double, double* %"OM", i64 45
  store double              0x0, double* %".2401"
  %".2403" = getelementptr inbounds double, double* %"OM", i64 46
  store double %"OM_LAnkSag_y", double* %".2403"
  %".2405" = getelementptr inbounds double, double* %"OM", i64 47
  store double              0x0, double* %".2405"
  %".2407" = getelementptr inbounds double, double* %"R", i64 135
  store double %"W_LAnkSag_00", double* %".2407"
  %".2409" = getelementptr inbounds double, double* %"R", i64 136
  store double              0x0, double* %".2409"
  %".2411" = getelementptr inbounds double, double* %"R", i64 137
  store double %"W_LAnkSag_02", double* %".2411"
  %".2413" = getelementptr inbounds double, double* %"R", i64 138
  store double              0x0, double* %".2413"
  %".2415" = getelementptr inbounds double, double* %"R", i64 139
  store double 0x3ff0000000000000, double* %".2415"
  %".2417" = getelementptr inbounds double, double* %"R", i64 140
  store double              0x0, double* %".2417"
  %".2419" = getelementptr inbounds double, double* %"R", i64 141
  store double %"W_LAnkSag_20", double* %".2419"
  %".2421" = getelementptr inbounds double, double* %"R", i64 142
  store double              0x0, double* %".2421"
  %".2423" = getelementptr inbounds double, double* %"R", i64 143
  store double %"W_LAnkSag_22", double* %".2423"
  %".2425" = getelementptr inbounds double, double* %"JdQd", i64 90
  store double %"JdQd_0_16", double* %".2425"
  %".2427" = getelementptr inbounds double, double* %"JdQd", i64 91
  store double              0x0, double* %".2427"
  %".2429" = getelementptr inbounds double, double* %"JdQd", i64 92
  store double %"JdQd_2_16", double* %".2429"
  %".2431" = getelementptr inbounds double, double* %"JdQd", i64 93
  store double              0x0, double* %".2431"
  %".2433" = getelementptr inbounds double, double* %"JdQd", i64 94
  store double              0x0, double* %".2433"
  %".2435" = getelementptr inbounds double, double* %"JdQd", i64 95
  store double              0x0, double* %".2435"
  %".2437" = getelementptr inbounds double, double* %"J", i64 810
  store double 0x3ff0000000000000, double* %".2437"
  %".2439" = getelementptr inbounds double, double* %"J", i64 829
  store double 0x3ff0000000000000, double* %".2439"
  %".2441" = getelementptr inbounds double, double* %"J", i64 812
  store double %"J_15_0_2", double* %".2441"
  %".2443" = getelementptr inbounds double, double* %"J", i64 830
  store double %"J_15_2_2", double* %".2443"
  %".2445" = getelementptr inbounds double, double* %"J", i64 848
  store double 0x3ff0000000000000, double* %".2445"
  %".2447" = getelementptr inbounds double, double* %"J", i64 816
  store double %"J_15_0_6", double* %".2447"
  %".2449" = getelementptr inbounds double, double* %"J", i64 834
  store double %"J_15_2_6", double* %".2449"
  %".2451" = getelementptr inbounds double, double* %"J", i64 852
  store double 0x3ff0000000000000, double* %".2451"
  %".2453" = getelementptr inbounds double, double* %"J", i64 817
  store double %"J_15_0_7", double* %".2453"
  %".2455" = getelementptr inbounds double, double* %"J", i64 835
  store double %"J_15_2_7", double* %".2455"
  %".2457" = getelementptr inbounds double, double* %"J", i64 853
  store double 0x3ff0000000000000, double* %".2457"
  %".2459" = getelementptr inbounds double, double* %"J", i64 818
  store double %"J_15_0_8", double* %".2459"
  %".2461" = getelementptr inbounds double, double* %"J", i64 836
  store double %"J_15_2_8", double* %".2461"
  %".2463" = getelementptr inbounds double, double* %"J", i64 854
  store double 0x3ff0000000000000, double* %".2463"
  %".2465" = getelementptr inbounds double, double* %"P", i64 48
  store double %"PT_l_leg_ft_x", double* %".2465"
  %".2467" = getelementptr inbounds double, double* %"P", i64 49
  store double %"P_LKneeSag_y", double* %".2467"
  %".2469" = getelementptr inbounds double, double* %"P", i64 50
  store double %"PT_l_leg_ft_z", double* %".2469"
  %".2471" = getelementptr inbounds double, double* %"V", i64 48
  store double %"V_0_17", double* %".2471"
  %".2473" = getelementptr inbounds double, double* %"V", i64 49
  store double              0x0, double* %".2473"
  %".2475" = getelementptr inbounds double, double* %"V", i64 50
  store double %"V_2_17", double* %".2475"
  %".2477" = getelementptr inbounds double, double* %"OM", i64 48
  store double              0x0, double* %".2477"
  %".2479" = getelementptr inbounds double, double* %"OM", i64 49
  store double %"OM_LAnkSag_y", double* %".2479"
  %".2481" = getelementptr inbounds double, double* %"OM", i64 50
  store double              0x0, double* %".2481"
  %".2483" = getelementptr inbounds double, double* %"R", i64 144
  store double %"W_LAnkSag_00", double* %".2483"
  %".2485" = getelementptr inbounds double, double* %"R", i64 145
  store double              0x0, double* %".2485"
  %".2487" = getelementptr inbounds double, double* %"R", i64 146
  store double %"W_LAnkSag_02", double* %".2487"
  %".2489" = getelementptr inbounds double, double* %"R", i64 147
  store double              0x0, double* %".2489"
  %".2491" = getelementptr inbounds double, double* %"R", i64 148
  store double 0x3ff0000000000000, double* %".2491"
  %".2493" = getelementptr inbounds double, double* %"R", i64 149
  store double              0x0, double* %".2493"
  %".2495" = getelementptr inbounds double, double* %"R", i64 150
  store double %"W_LAnkSag_20", double* %".2495"
  %".2497" = getelementptr inbounds double, double* %"R", i64 151
  store double              0x0, double* %".2497"
  %".2499" = getelementptr inbounds double, double* %"R", i64 152
  store double %"W_LAnkSag_22", double* %".2499"
  %".2501" = getelementptr inbounds double, double* %"JdQd", i64 96
  store double %"JdQd_0_17", double* %".2501"
  %".2503" = getelementptr inbounds double, double* %"JdQd", i64 97
  store double              0x0, double* %".2503"
  %".2505" = getelementptr inbounds double, double* %"JdQd", i64 98
  store double %"JdQd_2_17", double* %".2505"
  %".2507" = getelementptr inbounds double, double* %"JdQd", i64 99
  store double              0x0, double* %".2507"
  %".2509" = getelementptr inbounds double, double* %"JdQd", i64 100
  store double              0x0, double* %".2509"
  %".2511" = getelementptr inbounds double, double* %"JdQd", i64 101
  store double              0x0, double* %".2511"
  %".2513" = getelementptr inbounds double, double* %"J", i64 864
  store double 0x3ff0000000000000, double* %".2513"
  %".2515" = getelementptr inbounds double, double* %"J", i64 883
  store double 0x3ff0000000000000, double* %".2515"
  %".2517" = getelementptr inbounds double, double* %"J", i64 866
  store double %"J_16_0_2", double* %".2517"
  %".2519" = getelementptr inbounds double, double* %"J", i64 884
  store double %"J_16_2_2", double* %".2519"
  %".2521" = getelementptr inbounds double, double* %"J", i64 902
  store double 0x3ff0000000000000, double* %".2521"
  %".2523" = getelementptr inbounds double, double* %"J", i64 870
  store double %"J_16_0_6", double* %".2523"
  %".2525" = getelementptr inbounds double, double* %"J", i64 888
  store double %"J_16_2_6", double* %".2525"
  %".2527" = getelementptr inbounds double, double* %"J", i64 906
  store double 0x3ff0000000000000, double* %".2527"
  %".2529" = getelementptr inbounds double, double* %"J", i64 871
  store double %"J_16_0_7", double* %".2529"
  %".2531" = getelementptr inbounds double, double* %"J", i64 889
  store double %"J_16_2_7", double* %".2531"
  %".2533" = getelementptr inbounds double, double* %"J", i64 907
  store double 0x3ff0000000000000, double* %".2533"
  %".2535" = getelementptr inbounds double, double* %"J", i64 872
  store double %"J_16_0_8", double* %".2535"
  %".2537" = getelementptr inbounds double, double* %"J", i64 890
  store double %"J_16_2_8", double* %".2537"
  %".2539" = getelementptr inbounds double, double* %"J", i64 908
  store double 0x3ff0000000000000, double* %".2539"
  %".2541" = getelementptr inbounds double, double* %"P", i64 51
  store double %"P_LAnkSag_x", double* %".2541"
  %".2543" = getelementptr inbounds double, double* %"P", i64 52
  store double %"P_LKneeSag_y", double* %".2543"
  %".2545" = getelementptr inbounds double, double* %"P", i64 53
  store double %"P_LAnkSag_z", double* %".2545"
  %".2547" = getelementptr inbounds double, double* %"V", i64 51
  store double %"V_0_18", double* %".2547"
  %".2549" = getelementptr inbounds double, double* %"V", i64 52
  store double              0x0, double* %".2549"
  %".2551" = getelementptr inbounds double, double* %"V", i64 53
  store double %"V_2_18", double* %".2551"
  %".2553" = getelementptr inbounds double, double* %"OM", i64 51
  store double              0x0, double* %".2553"
  %".2555" = getelementptr inbounds double, double* %"OM", i64 52
  store double %"OM_LAnkSag_y", double* %".2555"
  %".2557" = getelementptr inbounds double, double* %"OM", i64 53
  store double              0x0, double* %".2557"
  %".2559" = getelementptr inbounds double, double* %"R", i64 153
  store double %"W_LAnkSag_00", double* %".2559"
  %".2561" = getelementptr inbounds double, double* %"R", i64 154
  store double              0x0, double* %".2561"
  %".2563" = getelementptr inbounds double, double* %"R", i64 155
  store double %"W_LAnkSag_02", double* %".2563"
  %".2565" = getelementptr inbounds double, double* %"R", i64 156
  store double              0x0, double* %".2565"
  %".2567" = getelementptr inbounds double, double* %"R", i64 157
  store double 0x3ff0000000000000, double* %".2567"
  %".2569" = getelementptr inbounds double, double* %"R", i64 158
  store double              0x0, double* %".2569"
  %".2571" = getelementptr inbounds double, double* %"R", i64 159
  store double %"W_LAnkSag_20", double* %".2571"
  %".2573" = getelementptr inbounds double, double* %"R", i64 160
  store double              0x0, double* %".2573"
  %".2575" = getelementptr inbounds double, double* %"R", i64 161
  store double %"W_LAnkSag_22", double* %".2575"
  %".2577" = getelementptr inbounds double, double* %"JdQd", i64 102
  store double %"JdQd_0_18", double* %".2577"
  %".2579" = getelementptr inbounds double, double* %"JdQd", i64 103
  store double              0x0, double* %".2579"
  %".2581" = getelementptr inbounds double, double* %"JdQd", i64 104
  store double %"JdQd_2_18", double* %".2581"
  %".2583" = getelementptr inbounds double, double* %"JdQd", i64 105
  store double              0x0, double* %".2583"
  %".2585" = getelementptr inbounds double, double* %"JdQd", i64 106
  store double              0x0, double* %".2585"
  %".2587" = getelementptr inbounds double, double* %"JdQd", i64 107
  store double              0x0, double* %".2587"
  %".2589" = getelementptr inbounds double, double* %"J", i64 918
  store double 0x3ff0000000000000, double* %".2589"
  %".2591" = getelementptr inbounds double, double* %"J", i64 937
  store double 0x3ff0000000000000, double* %".2591"
  %".2593" = getelementptr inbounds double, double* %"J", i64 920
  store double %"J_17_0_2", double* %".2593"
  %".2595" = getelementptr inbounds double, double* %"J", i64 938
  store double %"J_17_2_2", double* %".2595"
  %".2597" = getelementptr inbounds double, double* %"J", i64 956
  store double 0x3ff0000000000000, double* %".2597"
  %".2599" = getelementptr inbounds double, double* %"J", i64 924
  store double %"J_17_0_6", double* %".2599"
  %".2601" = getelementptr inbounds double, double* %"J", i64 942
  store double %"J_17_2_6", double* %".2601"
  %".2603" = getelementptr inbounds double, double* %"J", i64 960
  store double 0x3ff0000000000000, double* %".2603"
  %".2605" = getelementptr inbounds double, double* %"J", i64 925
  store double %"J_17_0_7", double* %".2605"
  %".2607" = getelementptr inbounds double, double* %"J", i64 943
  store double %"J_17_2_7", double* %".2607"
  %".2609" = getelementptr inbounds double, double* %"J", i64 961
  store double 0x3ff0000000000000, double* %".2609"
  %".2611" = getelementptr inbounds double, double* %"J", i64 962
  store double 0x3ff0000000000000, double* %".2611"
  %".2613" = getelementptr inbounds double, double* %"P", i64 54
  store double %"q_FB_T1", double* %".2613"
  %".2615" = getelementptr inbounds double, double* %"P", i64 55
  store double %"PT_r_hip_y", double* %".2615"
  %".2617" = getelementptr inbounds double, double* %"P", i64 56
  store double %"q_FB_T3", double* %".2617"
  %".2619" = getelementptr inbounds double, double* %"V", i64 54
  store double %"V_0_19", double* %".2619"
  %".2621" = getelementptr inbounds double, double* %"V", i64 55
  store double              0x0, double* %".2621"
  %".2623" = getelementptr inbounds double, double* %"V", i64 56
  store double %"V_2_19", double* %".2623"
  %".2625" = getelementptr inbounds double, double* %"OM", i64 54
  store double              0x0, double* %".2625"
  %".2627" = getelementptr inbounds double, double* %"OM", i64 55
  store double %"OM_RHipSag_y", double* %".2627"
  %".2629" = getelementptr inbounds double, double* %"OM", i64 56
  store double              0x0, double* %".2629"
  %".2631" = getelementptr inbounds double, double* %"R", i64 162
  store double %"W_RHipSag_00", double* %".2631"
  %".2633" = getelementptr inbounds double, double* %"R", i64 163
  store double              0x0, double* %".2633"
  %".2635" = getelementptr inbounds double, double* %"R", i64 164
  store double %"W_RHipSag_02", double* %".2635"
  %".2637" = getelementptr inbounds double, double* %"R", i64 165
  store double              0x0, double* %".2637"
  %".2639" = getelementptr inbounds double, double* %"R", i64 166
  store double 0x3ff0000000000000, double* %".2639"
  %".2641" = getelementptr inbounds double, double* %"R", i64 167
  store double              0x0, double* %".2641"
  %".2643" = getelementptr inbounds double, double* %"R", i64 168
  store double %"W_RHipSag_20", double* %".2643"
  %".2645" = getelementptr inbounds double, double* %"R", i64 169
  store double              0x0, double* %".2645"
  %".2647" = getelementptr inbounds double, double* %"R", i64 170
  store double %"W_RHipSag_22", double* %".2647"
  %".2649" = getelementptr inbounds double, double* %"JdQd", i64 108
  store double              0x0, double* %".2649"
  %".2651" = getelementptr inbounds double, double* %"JdQd", i64 109
  store double              0x0, double* %".2651"
  %".2653" = getelementptr inbounds double, double* %"JdQd", i64 110
  store double              0x0, double* %".2653"
  %".2655" = getelementptr inbounds double, double* %"JdQd", i64 111
  store double              0x0, double* %".2655"
  %".2657" = getelementptr inbounds double, double* %"JdQd", i64 112
  store double              0x0, double* %".2657"
  %".2659" = getelementptr inbounds double, double* %"JdQd", i64 113
  store double              0x0, double* %".2659"
  %".2661" = getelementptr inbounds double, double* %"J", i64 972
  store double 0x3ff0000000000000, double* %".2661"
  %".2663" = getelementptr inbounds double, double* %"J", i64 991
  store double 0x3ff0000000000000, double* %".2663"
  %".2665" = getelementptr inbounds double, double* %"J", i64 1010
  store double 0x3ff0000000000000, double* %".2665"
  %".2667" = getelementptr inbounds double, double* %"J", i64 1011
  store double 0x3ff0000000000000, double* %".2667"
  %".2669" = getelementptr inbounds double, double* %"P", i64 57
  store double %"q_FB_T1", double* %".2669"
  %".2671" = getelementptr inbounds double, double* %"P", i64 58
  store double %"PT_l_hip_y", double* %".2671"
  %".2673" = getelementptr inbounds double, double* %"P", i64 59
  store double %"q_FB_T3", double* %".2673"
  %".2675" = getelementptr inbounds double, double* %"V", i64 57
  store double %"V_0_20", double* %".2675"
  %".2677" = getelementptr inbounds double, double* %"V", i64 58
  store double              0x0, double* %".2677"
  %".2679" = getelementptr inbounds double, double* %"V", i64 59
  store double %"V_2_20", double* %".2679"
  %".2681" = getelementptr inbounds double, double* %"OM", i64 57
  store double              0x0, double* %".2681"
  %".2683" = getelementptr inbounds double, double* %"OM", i64 58
  store double %"OM_LHipSag_y", double* %".2683"
  %".2685" = getelementptr inbounds double, double* %"OM", i64 59
  store double              0x0, double* %".2685"
  %".2687" = getelementptr inbounds double, double* %"R", i64 171
  store double %"W_LHipSag_00", double* %".2687"
  %".2689" = getelementptr inbounds double, double* %"R", i64 172
  store double              0x0, double* %".2689"
  %".2691" = getelementptr inbounds double, double* %"R", i64 173
  store double %"W_LHipSag_02", double* %".2691"
  %".2693" = getelementptr inbounds double, double* %"R", i64 174
  store double              0x0, double* %".2693"
  %".2695" = getelementptr inbounds double, double* %"R", i64 175
  store double 0x3ff0000000000000, double* %".2695"
  %".2697" = getelementptr inbounds double, double* %"R", i64 176
  store double              0x0, double* %".2697"
  %".2699" = getelementptr inbounds double, double* %"R", i64 177
  store double %"W_LHipSag_20", double* %".2699"
  %".2701" = getelementptr inbounds double, double* %"R", i64 178
  store double              0x0, double* %".2701"
  %".2703" = getelementptr inbounds double, double* %"R", i64 179
  store double %"W_LHipSag_22", double* %".2703"
  %".2705" = getelementptr inbounds double, double* %"JdQd", i64 114
  store double              0x0, double* %".2705"
  %".2707" = getelementptr inbounds double, double* %"JdQd", i64 115
  store double              0x0, double* %".2707"
  %".2709" = getelementptr inbounds double, double* %"JdQd", i64 116
  store double              0x0, double* %".2709"
  %".2711" = getelementptr inbounds double, double* %"JdQd", i64 117
  store double              0x0, double* %".2711"
  %".2713" = getelementptr inbounds double, double* %"JdQd", i64 118
  store double              0x0, double* %".2713"
  %".2715" = getelementptr inbounds double, double* %"JdQd", i64 119
  store double              0x0, double* %".2715"
  %".2717" = getelementptr inbounds double, double* %"J", i64 1026
  store double 0x3ff0000000000000, double* %".2717"
  %".2719" = getelementptr inbounds double, double* %"J", i64 1045
  store double 0x3ff0000000000000, double* %".2719"
  %".2721" = getelementptr inbounds double, double* %"J", i64 1064
  store double 0x3ff0000000000000, double* %".2721"
  %".2723" = getelementptr inbounds double, double* %"J", i64 1068
  store double 0x3ff0000000000000, double* %".2723"
  %".2725" = getelementptr inbounds double, double* %"P", i64 60
  store double %"q_FB_T1", double* %".2725"
  %".2727" = getelementptr inbounds double, double* %"P", i64 61
  store double              0x0, double* %".2727"
  %".2729" = getelementptr inbounds double, double* %"P", i64 62
  store double %"q_FB_T3", double* %".2729"
  %".2731" = getelementptr inbounds double, double* %"V", i64 60
  store double %"V_0_21", double* %".2731"
  %".2733" = getelementptr inbounds double, double* %"V", i64 61
  store double              0x0, double* %".2733"
  %".2735" = getelementptr inbounds double, double* %"V", i64 62
  store double %"V_2_21", double* %".2735"
  %".2737" = getelementptr inbounds double, double* %"OM", i64 60
  store double              0x0, double* %".2737"
  %".2739" = getelementptr inbounds double, double* %"OM", i64 61
  store double %"qd_FB_R2", double* %".2739"
  %".2741" = getelementptr inbounds double, double* %"OM", i64 62
  store double              0x0, double* %".2741"
  %".2743" = getelementptr inbounds double, double* %"R", i64 180
  store double %"C_FB_R2", double* %".2743"
  %".2745" = getelementptr inbounds double, double* %"R", i64 181
  store double              0x0, double* %".2745"
  %".2747" = getelementptr inbounds double, double* %"R", i64 182
  store double %"S_FB_R2", double* %".2747"
  %".2749" = getelementptr inbounds double, double* %"R", i64 183
  store double              0x0, double* %".2749"
  %".2751" = getelementptr inbounds double, double* %"R", i64 184
  store double 0x3ff0000000000000, double* %".2751"
  %".2753" = getelementptr inbounds double, double* %"R", i64 185
  store double              0x0, double* %".2753"
  %".2755" = getelementptr inbounds double, double* %"R", i64 186
  store double %".1240", double* %".2755"
  %".2757" = getelementptr inbounds double, double* %"R", i64 187
  store double              0x0, double* %".2757"
  %".2759" = getelementptr inbounds double, double* %"R", i64 188
  store double %"C_FB_R2", double* %".2759"
  %".2761" = getelementptr inbounds double, double* %"JdQd", i64 120
  store double              0x0, double* %".2761"
  %".2763" = getelementptr inbounds double, double* %"JdQd", i64 121
  store double              0x0, double* %".2763"
  %".2765" = getelementptr inbounds double, double* %"JdQd", i64 122
  store double              0x0, double* %".2765"
  %".2767" = getelementptr inbounds double, double* %"JdQd", i64 123
  store double              0x0, double* %".2767"
  %".2769" = getelementptr inbounds double, double* %"JdQd", i64 124
  store double              0x0, double* %".2769"
  %".2771" = getelementptr inbounds double, double* %"JdQd", i64 125
  store double              0x0, double* %".2771"
  %".2773" = getelementptr inbounds double, double* %"J", i64 1080
  store double 0x3ff0000000000000, double* %".2773"
  %".2775" = getelementptr inbounds double, double* %"J", i64 1099
  store double 0x3ff0000000000000, double* %".2775"
  %".2777" = getelementptr inbounds double, double* %"J", i64 1118
  store double 0x3ff0000000000000, double* %".2777"
  %".2779" = getelementptr inbounds double, double* %"P", i64 63
  store double %"PT_imu_x", double* %".2779"
  %".2781" = getelementptr inbounds double, double* %"P", i64 64
  store double %"d_imu_link_y", double* %".2781"
  %".2783" = getelementptr inbounds double, double* %"P", i64 65
  store double %"PT_imu_z", double* %".2783"
  %".2785" = getelementptr inbounds double, double* %"V", i64 63
  store double %"V_0_22", double* %".2785"
  %".2787" = getelementptr inbounds double, double* %"V", i64 64
  store double              0x0, double* %".2787"
  %".2789" = getelementptr inbounds double, double* %"V", i64 65
  store double %"V_2_22", double* %".2789"
  %".2791" = getelementptr inbounds double, double* %"OM", i64 63
  store double              0x0, double* %".2791"
  %".2793" = getelementptr inbounds double, double* %"OM", i64 64
  store double %"qd_FB_R2", double* %".2793"
  %".2795" = getelementptr inbounds double, double* %"OM", i64 65
  store double              0x0, double* %".2795"
  %".2797" = getelementptr inbounds double, double* %"R", i64 189
  store double              0x0, double* %".2797"
  %".2799" = getelementptr inbounds double, double* %"R", i64 190
  store double %"S_FB_R2", double* %".2799"
  %".2801" = getelementptr inbounds double, double* %"R", i64 191
  store double %"C_FB_R2", double* %".2801"
  %".2803" = getelementptr inbounds double, double* %"R", i64 192
  store double 0x3ff0000000000000, double* %".2803"
  %".2805" = getelementptr inbounds double, double* %"R", i64 193
  store double              0x0, double* %".2805"
  %".2807" = getelementptr inbounds double, double* %"R", i64 194
  store double              0x0, double* %".2807"
  %".2809" = getelementptr inbounds double, double* %"R", i64 195
  store double              0x0, double* %".2809"
  %".2811" = getelementptr inbounds double, double* %"R", i64 196
  store double %"C_FB_R2", double* %".2811"
  %".2813" = getelementptr inbounds double, double* %"R", i64 197
  store double %".1243", double* %".2813"
  %".2815" = getelementptr inbounds double, double* %"JdQd", i64 126
  store double %"JdQd_0_19", double* %".2815"
  %".2817" = getelementptr inbounds double, double* %"JdQd", i64 127
  store double              0x0, double* %".2817"
  %".2819" = getelementptr inbounds double, double* %"JdQd", i64 128
  store double %"JdQd_2_19", double* %".2819"
  %".2821" = getelementptr inbounds double, double* %"JdQd", i64 129
  store double              0x0, double* %".2821"
  %".2823" = getelementptr inbounds double, double* %"JdQd", i64 130
  store double              0x0, double* %".2823"
  %".2825" = getelementptr inbounds double, double* %"JdQd", i64 131
  store double              0x0, double* %".2825"
  %".2827" = getelementptr inbounds double, double* %"J", i64 1134
  store double 0x3ff0000000000000, double* %".2827"
  %".2829" = getelementptr inbounds double, double* %"J", i64 1153
  store double 0x3ff0000000000000, double* %".2829"
  %".2831" = getelementptr inbounds double, double* %"J", i64 1136
  store double %"J_21_0_2", double* %".2831"
  %".2833" = getelementptr inbounds double, double* %"J", i64 1154
  store double %"J_21_2_2", double* %".2833"
  %".2835" = getelementptr inbounds double, double* %"J", i64 1172
  store double 0x3ff0000000000000, double* %".2835"
  %".2837" = getelementptr inbounds double, double* %"P", i64 66
  store double %"PT_trunk_com_x", double* %".2837"
  %".2839" = getelementptr inbounds double, double* %"P", i64 67
  store double %"dpt_trunk_com_y", double* %".2839"
  %".2841" = getelementptr inbounds double, double* %"P", i64 68
  store double %"PT_trunk_com_z", double* %".2841"
  %".2843" = getelementptr inbounds double, double* %"V", i64 66
  store double %"V_0_23", double* %".2843"
  %".2845" = getelementptr inbounds double, double* %"V", i64 67
  store double              0x0, double* %".2845"
  %".2847" = getelementptr inbounds double, double* %"V", i64 68
  store double %"V_2_23", double* %".2847"
  %".2849" = getelementptr inbounds double, double* %"OM", i64 66
  store double              0x0, double* %".2849"
  %".2851" = getelementptr inbounds double, double* %"OM", i64 67
  store double %"qd_FB_R2", double* %".2851"
  %".2853" = getelementptr inbounds double, double* %"OM", i64 68
  store double              0x0, double* %".2853"
  %".2855" = getelementptr inbounds double, double* %"R", i64 198
  store double %"C_FB_R2", double* %".2855"
  %".2857" = getelementptr inbounds double, double* %"R", i64 199
  store double              0x0, double* %".2857"
  %".2859" = getelementptr inbounds double, double* %"R", i64 200
  store double %"S_FB_R2", double* %".2859"
  %".2861" = getelementptr inbounds double, double* %"R", i64 201
  store double              0x0, double* %".2861"
  %".2863" = getelementptr inbounds double, double* %"R", i64 202
  store double 0x3ff0000000000000, double* %".2863"
  %".2865" = getelementptr inbounds double, double* %"R", i64 203
  store double              0x0, double* %".2865"
  %".2867" = getelementptr inbounds double, double* %"R", i64 204
  store double %".1246", double* %".2867"
  %".2869" = getelementptr inbounds double, double* %"R", i64 205
  store double              0x0, double* %".2869"
  %".2871" = getelementptr inbounds double, double* %"R", i64 206
  store double %"C_FB_R2", double* %".2871"
  %".2873" = getelementptr inbounds double, double* %"JdQd", i64 132
  store double %"JdQd_0_20", double* %".2873"
  %".2875" = getelementptr inbounds double, double* %"JdQd", i64 133
  store double              0x0, double* %".2875"
  %".2877" = getelementptr inbounds double, double* %"JdQd", i64 134
  store double %"JdQd_2_20", double* %".2877"
  %".2879" = getelementptr inbounds double, double* %"JdQd", i64 135
  store double              0x0, double* %".2879"
  %".2881" = getelementptr inbounds double, double* %"JdQd", i64 136
  store double              0x0, double* %".2881"
  %".2883" = getelementptr inbounds double, double* %"JdQd", i64 137
  store double              0x0, double* %".2883"
  %".2885" = getelementptr inbounds double, double* %"J", i64 1188
  store double 0x3ff0000000000000, double* %".2885"
  %".2887" = getelementptr inbounds double, double* %"J", i64 1207
  store double 0x3ff0000000000000, double* %".2887"
  %".2889" = getelementptr inbounds double, double* %"J", i64 1190
  store double %"J_22_0_2", double* %".2889"
  %".2891" = getelementptr inbounds double, double* %"J", i64 1208
  store double %"J_22_2_2", double* %".2891"
  %".2893" = getelementptr inbounds double, double* %"J", i64 1226
  store double 0x3ff0000000000000, double* %".2893"
  %".2895" = getelementptr inbounds double, double* %"P", i64 69
  store double %"PT_r_neck_x", double* %".2895"
  %".2897" = getelementptr inbounds double, double* %"P", i64 70
  store double %"dpt_r_neck_y", double* %".2897"
  %".2899" = getelementptr inbounds double, double* %"P", i64 71
  store double %"PT_r_neck_z", double* %".2899"
  %".2901" = getelementptr inbounds double, double* %"V", i64 69
  store double %"V_0_24", double* %".2901"
  %".2903" = getelementptr inbounds double, double* %"V", i64 70
  store double              0x0, double* %".2903"
  %".2905" = getelementptr inbounds double, double* %"V", i64 71
  store double %"V_2_24", double* %".2905"
  %".2907" = getelementptr inbounds double, double* %"OM", i64 69
  store double              0x0, double* %".2907"
  %".2909" = getelementptr inbounds double, double* %"OM", i64 70
  store double %"qd_FB_R2", double* %".2909"
  %".2911" = getelementptr inbounds double, double* %"OM", i64 71
  store double              0x0, double* %".2911"
  %".2913" = getelementptr inbounds double, double* %"R", i64 207
  store double %"C_FB_R2", double* %".2913"
  %".2915" = getelementptr inbounds double, double* %"R", i64 208
  store double              0x0, double* %".2915"
  %".2917" = getelementptr inbounds double, double* %"R", i64 209
  store double %"S_FB_R2", double* %".2917"
  %".2919" = getelementptr inbounds double, double* %"R", i64 210
  store double              0x0, double* %".2919"
  %".2921" = getelementptr inbounds double, double* %"R", i64 211
  store double 0x3ff0000000000000, double* %".2921"
  %".2923" = getelementptr inbounds double, double* %"R", i64 212
  store double              0x0, double* %".2923"
  %".2925" = getelementptr inbounds double, double* %"R", i64 213
  store double %".1249", double* %".2925"
  %".2927" = getelementptr inbounds double, double* %"R", i64 214
  store double              0x0, double* %".2927"
  %".2929" = getelementptr inbounds double, double* %"R", i64 215
  store double %"C_FB_R2", double* %".2929"
  %".2931" = getelementptr inbounds double, double* %"JdQd", i64 138
  store double %"JdQd_0_21", double* %".2931"
  %".2933" = getelementptr inbounds double, double* %"JdQd", i64 139
  store double              0x0, double* %".2933"
  %".2935" = getelementptr inbounds double, double* %"JdQd", i64 140
  store double %"JdQd_2_21", double* %".2935"
  %".2937" = getelementptr inbounds double, double* %"JdQd", i64 141
  store double              0x0, double* %".2937"
  %".2939" = getelementptr inbounds double, double* %"JdQd", i64 142
  store double              0x0, double* %".2939"
  %".2941" = getelementptr inbounds double, double* %"JdQd", i64 143
  store double              0x0, double* %".2941"
  %".2943" = getelementptr inbounds double, double* %"J", i64 1242
  store double 0x3ff0000000000000, double* %".2943"
  %".2945" = getelementptr inbounds double, double* %"J", i64 1261
  store double 0x3ff0000000000000, double* %".2945"
  %".2947" = getelementptr inbounds double, double* %"J", i64 1244
  store double %"J_23_0_2", double* %".2947"
  %".2949" = getelementptr inbounds double, double* %"J", i64 1262
  store double %"J_23_2_2", double* %".2949"
  %".2951" = getelementptr inbounds double, double* %"J", i64 1280
  store double 0x3ff0000000000000, double* %".2951"
  %".2953" = getelementptr inbounds double, double* %"P", i64 72
  store double %"PT_l_neck_x", double* %".2953"
  %".2955" = getelementptr inbounds double, double* %"P", i64 73
  store double %"dpt_l_neck_y", double* %".2955"
  %".2957" = getelementptr inbounds double, double* %"P", i64 74
  store double %"PT_l_neck_z", double* %".2957"
  %".2959" = getelementptr inbounds double, double* %"V", i64 72
  store double %"V_0_25", double* %".2959"
  %".2961" = getelementptr inbounds double, double* %"V", i64 73
  store double              0x0, double* %".2961"
  %".2963" = getelementptr inbounds double, double* %"V", i64 74
  store double %"V_2_25", double* %".2963"
  %".2965" = getelementptr inbounds double, double* %"OM", i64 72
  store double              0x0, double* %".2965"
  %".2967" = getelementptr inbounds double, double* %"OM", i64 73
  store double %"qd_FB_R2", double* %".2967"
  %".2969" = getelementptr inbounds double, double* %"OM", i64 74
  store double              0x0, double* %".2969"
  %".2971" = getelementptr inbounds double, double* %"R", i64 216
  store double %"C_FB_R2", double* %".2971"
  %".2973" = getelementptr inbounds double, double* %"R", i64 217
  store double              0x0, double* %".2973"
  %".2975" = getelementptr inbounds double, double* %"R", i64 218
  store double %"S_FB_R2", double* %".2975"
  %".2977" = getelementptr inbounds double, double* %"R", i64 219
  store double              0x0, double* %".2977"
  %".2979" = getelementptr inbounds double, double* %"R", i64 220
  store double 0x3ff0000000000000, double* %".2979"
  %".2981" = getelementptr inbounds double, double* %"R", i64 221
  store double              0x0, double* %".2981"
  %".2983" = getelementptr inbounds double, double* %"R", i64 222
  store double %".1252", double* %".2983"
  %".2985" = getelementptr inbounds double, double* %"R", i64 223
  store double              0x0, double* %".2985"
  %".2987" = getelementptr inbounds double, double* %"R", i64 224
  store double %"C_FB_R2", double* %".2987"
  %".2989" = getelementptr inbounds double, double* %"JdQd", i64 144
  store double %"JdQd_0_22", double* %".2989"
  %".2991" = getelementptr inbounds double, double* %"JdQd", i64 145
  store double              0x0, double* %".2991"
  %".2993" = getelementptr inbounds double, double* %"JdQd", i64 146
  store double %"JdQd_2_22", double* %".2993"
  %".2995" = getelementptr inbounds double, double* %"JdQd", i64 147
  store double              0x0, double* %".2995"
  %".2997" = getelementptr inbounds double, double* %"JdQd", i64 148
  store double              0x0, double* %".2997"
  %".2999" = getelementptr inbounds double, double* %"JdQd", i64 149
  store double              0x0, double* %".2999"
  %".3001" = getelementptr inbounds double, double* %"J", i64 1296
  store double 0x3ff0000000000000, double* %".3001"
  %".3003" = getelementptr inbounds double, double* %"J", i64 1315
  store double 0x3ff0000000000000, double* %".3003"
  %".3005" = getelementptr inbounds double, double* %"J", i64 1298
  store double %"J_24_0_2", double* %".3005"
  %".3007" = getelementptr inbounds double, double* %"J", i64 1316
  store double %"J_24_2_2", double* %".3007"
  %".3009" = getelementptr inbounds double, double* %"J", i64 1334
  store double 0x3ff0000000000000, double* %".3009"
  ret void
}

declare void @"llvm.memset.p0i8.i64"(i8* %".1", i8 %".2", i64 %".3", i1 %".4")

declare double @"llvm.cos.f64"(double %".1")

declare double @"llvm.sin.f64"(double %".1")
