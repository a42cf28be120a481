; ModuleID = "mbs_coman_groundwalker_point_kinematics_a6233d5d105e466c"
target triple = "unknown-unknown-unknown"
target datalayout = ""

define void @"mbs_coman_groundwalker_point_kinematics_a6233d5d105e466c"(double* noalias %"q", double* noalias %"qd", double* noalias %"params", double* noalias %"P", double* noalias %"R", double* noalias %"V", double* noalias %"OM") noinline nounwind
{
entry:
  %".9" = getelementptr inbounds double, double* %"q", i64 2
  %".10" = load double, double* %".9"
  %"C_FB_R2" = call double @"llvm.cos.f64"(double %".10")
  %".12" = getelementptr inbounds double, double* %"q", i64 3
  %".13" = load double, double* %".12"
  %"C_RHipSag" = call double @"llvm.cos.f64"(double %".13")
  %".15" = fmul double %"C_FB_R2", %"C_RHipSag"
  %".16" = getelementptr inbounds double, double* %"q", i64 2
  %".17" = load double, double* %".16"
  %"S_FB_R2" = call double @"llvm.sin.f64"(double %".17")
  %".19" = getelementptr inbounds double, double* %"q", i64 3
  %".20" = load double, double* %".19"
  %"S_RHipSag" = call double @"llvm.sin.f64"(double %".20")
  %".22" = fmul double %"S_FB_R2", %"S_RHipSag"
  %"W_RHipSag_00" = fsub double %".15", %".22"
  %".24" = fmul double %"C_FB_R2", %"S_RHipSag"
  %".25" = fmul double %"C_RHipSag", %"S_FB_R2"
  %"W_RHipSag_02" = fadd double %".24", %".25"
  %".27" = getelementptr inbounds double, double* %"q", i64 4
  %".28" = load double, double* %".27"
  %"C_RKneeSag" = call double @"llvm.cos.f64"(double %".28")
  %".30" = fmul double %"C_RKneeSag", %"W_RHipSag_00"
  %".31" = getelementptr inbounds double, double* %"q", i64 4
  %".32" = load double, double* %".31"
  %"S_RKneeSag" = call double @"llvm.sin.f64"(double %".32")
  %".34" = fmul double %"S_RKneeSag", %"W_RHipSag_02"
  %"W_RKneeSag_00" = fsub double %".30", %".34"
  %".36" = fmul double %"C_RKneeSag", %"W_RHipSag_02"
  %".37" = fmul double %"S_RKneeSag", %"W_RHipSag_00"
  %"W_RKneeSag_02" = fadd double %".36", %".37"
  %".39" = getelementptr inbounds double, double* %"q", i64 5
  %".40" = load double, double* %".39"
  %"C_RAnkSag" = call double @"llvm.cos.f64"(double %".40")
  %".42" = fmul double %"C_RAnkSag", %"W_RKneeSag_00"
  %".43" = getelementptr inbounds double, double* %"q", i64 5
  %".44" = load double, double* %".43"
  %"S_RAnkSag" = call double @"llvm.sin.f64"(double %".44")
  %".46" = fmul double %"S_RAnkSag", %"W_RKneeSag_02"
  %"W_RAnkSag_00" = fsub double %".42", %".46"
  %".48" = fmul double %"C_RAnkSag", %"W_RKneeSag_02"
  %".49" = fmul double %"S_RAnkSag", %"W_RKneeSag_00"
  %"W_RAnkSag_02" = fadd double %".48", %".49"
  %".51" = getelementptr inbounds double, double* %"q", i64 0
  %"q_FB_T1" = load double, double* %".51"
  %".53" = getelementptr inbounds double, double* %"params", i64 54
  %"d_RLowLeg_z" = load double, double* %".53"
  %".55" = getelementptr inbounds double, double* %"params", i64 41
  %"d_RThighLowLeg_z" = load double, double* %".55"
  %".57" = fadd double %"d_RLowLeg_z", %"d_RThighLowLeg_z"
  %".58" = fmul double %"W_RHipSag_02", %".57"
  %"P_RKneeSag_x" = fadd double %"q_FB_T1", %".58"
  %".60" = getelementptr inbounds double, double* %"params", i64 67
  %"d_RFootmot_z" = load double, double* %".60"
  %".62" = fmul double %"W_RKneeSag_02", %"d_RFootmot_z"
  %"P_RAnkSag_x" = fadd double %"P_RKneeSag_x", %".62"
  %".64" = getelementptr inbounds double, double* %"params", i64 351
  %"dpt_r_heel_x" = load double, double* %".64"
  %".66" = fmul double %"W_RAnkSag_00", %"dpt_r_heel_x"
  %".67" = fadd double %"P_RAnkSag_x", %".66"
  %".68" = getelementptr inbounds double, double* %"params", i64 353
  %"dpt_r_heel_z" = load double, double* %".68"
  %".70" = fmul double %"W_RAnkSag_02", %"dpt_r_heel_z"
  %"PT_r_heel_x" = fadd double %".67", %".70"
  %".72" = getelementptr inbounds double, double* %"params", i64 14
  %"d_RHipMot_y" = load double, double* %".72"
  %".74" = getelementptr inbounds double, double* %"params", i64 27
  %"d_RThighUpLeg_y" = load double, double* %".74"
  %"P_RKneeSag_y" = fadd double %"d_RHipMot_y", %"d_RThighUpLeg_y"
  %".77" = fsub double 0x8000000000000000, %"C_FB_R2"
  %".78" = fmul double %".77", %"S_RHipSag"
  %".79" = fmul double %"C_RHipSag", %"S_FB_R2"
  %"W_RHipSag_20" = fsub double %".78", %".79"
  %".81" = fmul double %"C_FB_R2", %"C_RHipSag"
  %".82" = fmul double %"S_FB_R2", %"S_RHipSag"
  %"W_RHipSag_22" = fsub double %".81", %".82"
  %".84" = fmul double %"C_RKneeSag", %"W_RHipSag_20"
  %".85" = fmul double %"S_RKneeSag", %"W_RHipSag_22"
  %"W_RKneeSag_20" = fsub double %".84", %".85"
  %".87" = fmul double %"C_RKneeSag", %"W_RHipSag_22"
  %".88" = fmul double %"S_RKneeSag", %"W_RHipSag_20"
  %"W_RKneeSag_22" = fadd double %".87", %".88"
  %".90" = fmul double %"C_RAnkSag", %"W_RKneeSag_20"
  %".91" = fmul double %"S_RAnkSag", %"W_RKneeSag_22"
  %"W_RAnkSag_20" = fsub double %".90", %".91"
  %".93" = fmul double %"C_RAnkSag", %"W_RKneeSag_22"
  %".94" = fmul double %"S_RAnkSag", %"W_RKneeSag_20"
  %"W_RAnkSag_22" = fadd double %".93", %".94"
  %".96" = getelementptr inbounds double, double* %"q", i64 1
  %"q_FB_T3" = load double, double* %".96"
  %".98" = fadd double %"d_RLowLeg_z", %"d_RThighLowLeg_z"
  %".99" = fmul double %"W_RHipSag_22", %".98"
  %"P_RKneeSag_z" = fadd double %"q_FB_T3", %".99"
  %".101" = fmul double %"W_RKneeSag_22", %"d_RFootmot_z"
  %"P_RAnkSag_z" = fadd double %"P_RKneeSag_z", %".101"
  %".103" = fmul double %"W_RAnkSag_20", %"dpt_r_heel_x"
  %".104" = fadd double %"P_RAnkSag_z", %".103"
  %".105" = fmul double %"W_RAnkSag_22", %"dpt_r_heel_z"
  %"PT_r_heel_z" = fadd double %".104", %".105"
  %".107" = getelementptr inbounds double, double* %"qd", i64 2
  %"qd_FB_R2" = load double, double* %".107"
  %".109" = getelementptr inbounds double, double* %"qd", i64 3
  %"qd_RHipSag" = load double, double* %".109"
  %"OM_RHipSag_y" = fadd double %"qd_FB_R2", %"qd_RHipSag"
  %".112" = getelementptr inbounds double, double* %"qd", i64 4
  %"qd_RKneeSag" = load double, double* %".112"
  %"OM_RKneeSag_y" = fadd double %"OM_RHipSag_y", %"qd_RKneeSag"
  %".115" = getelementptr inbounds double, double* %"qd", i64 0
  %"qd_FB_T1" = load double, double* %".115"
  %".117" = fmul double %"C_FB_R2", %"qd_FB_T1"
  %".118" = getelementptr inbounds double, double* %"qd", i64 1
  %"qd_FB_T3" = load double, double* %".118"
  %".120" = fmul double %"S_FB_R2", %"qd_FB_T3"
  %"V_FB_R2_x" = fsub double %".117", %".120"
  %".122" = fmul double %"C_FB_R2", %"qd_FB_T3"
  %".123" = fmul double %"S_FB_R2", %"qd_FB_T1"
  %"V_FB_R2_z" = fadd double %".122", %".123"
  %".125" = fmul double %"C_RHipSag", %"V_FB_R2_x"
  %".126" = fmul double %"S_RHipSag", %"V_FB_R2_z"
  %"V_RHipSag_x" = fsub double %".125", %".126"
  %".128" = fmul double %"C_RHipSag", %"V_FB_R2_z"
  %".129" = fmul double %"S_RHipSag", %"V_FB_R2_x"
  %"V_RHipSag_z" = fadd double %".128", %".129"
  %".131" = fadd double %"d_RLowLeg_z", %"d_RThighLowLeg_z"
  %".132" = fmul double %"OM_RHipSag_y", %".131"
  %".133" = fadd double %"V_RHipSag_x", %".132"
  %".134" = fmul double %"C_RKneeSag", %".133"
  %".135" = fmul double %"S_RKneeSag", %"V_RHipSag_z"
  %"V_RKneeSag_x" = fsub double %".134", %".135"
  %".137" = fmul double %"C_RKneeSag", %"V_RHipSag_z"
  %".138" = fadd double %"d_RLowLeg_z", %"d_RThighLowLeg_z"
  %".139" = fmul double %"OM_RHipSag_y", %".138"
  %".140" = fadd double %"V_RHipSag_x", %".139"
  %".141" = fmul double %"S_RKneeSag", %".140"
  %"V_RKneeSag_z" = fadd double %".137", %".141"
  %".143" = fmul double %"OM_RKneeSag_y", %"d_RFootmot_z"
  %".144" = fadd double %"V_RKneeSag_x", %".143"
  %".145" = fmul double %"C_RAnkSag", %".144"
  %".146" = fmul double %"S_RAnkSag", %"V_RKneeSag_z"
  %"V_RAnkSag_x" = fsub double %".145", %".146"
  %".148" = fmul double %"C_RAnkSag", %"V_RKneeSag_z"
  %".149" = fmul double %"OM_RKneeSag_y", %"d_RFootmot_z"
  %".150" = fadd double %"V_RKneeSag_x", %".149"
  %".151" = fmul double %"S_RAnkSag", %".150"
  %"V_RAnkSag_z" = fadd double %".148", %".151"
  %".153" = getelementptr inbounds double, double* %"qd", i64 5
  %"qd_RAnkSag" = load double, double* %".153"
  %"OM_RAnkSag_y" = fadd double %"OM_RKneeSag_y", %"qd_RAnkSag"
  %"WD_r_heel_x" = fmul double %"OM_RAnkSag_y", %"dpt_r_heel_z"
  %".157" = fsub double 0x8000000000000000, %"OM_RAnkSag_y"
  %"WD_r_heel_z" = fmul double %".157", %"dpt_r_heel_x"
  %".159" = fadd double %"V_RAnkSag_x", %"WD_r_heel_x"
  %".160" = fmul double %"W_RAnkSag_00", %".159"
  %".161" = fadd double %"V_RAnkSag_z", %"WD_r_heel_z"
  %".162" = fmul double %"W_RAnkSag_02", %".161"
  %"V_0" = fadd double %".160", %".162"
  %".164" = fadd double %"V_RAnkSag_x", %"WD_r_heel_x"
  %".165" = fmul double %"W_RAnkSag_20", %".164"
  %".166" = fadd double %"V_RAnkSag_z", %"WD_r_heel_z"
  %".167" = fmul double %"W_RAnkSag_22", %".166"
  %"V_2" = fadd double %".165", %".167"
  %".169" = getelementptr inbounds double, double* %"params", i64 354
  %"dpt_r_ball_x" = load double, double* %".169"
  %".171" = fmul double %"W_RAnkSag_00", %"dpt_r_ball_x"
  %".172" = fadd double %"P_RAnkSag_x", %".171"
  %".173" = getelementptr inbounds double, double* %"params", i64 356
  %"dpt_r_ball_z" = load double, double* %".173"
  %".175" = fmul double %"W_RAnkSag_02", %"dpt_r_ball_z"
  %"PT_r_ball_x" = fadd double %".172", %".175"
  %".177" = fmul double %"W_RAnkSag_20", %"dpt_r_ball_x"
  %".178" = fadd double %"P_RAnkSag_z", %".177"
  %".179" = fmul double %"W_RAnkSag_22", %"dpt_r_ball_z"
  %"PT_r_ball_z" = fadd double %".178", %".179"
  %"WD_r_ball_x" = fmul double %"OM_RAnkSag_y", %"dpt_r_ball_z"
  %".182" = fsub double 0x8000000000000000, %"OM_RAnkSag_y"
  %"WD_r_ball_z" = fmul double %".182", %"dpt_r_ball_x"
  %".184" = fadd double %"V_RAnkSag_x", %"WD_r_ball_x"
  %".185" = fmul double %"W_RAnkSag_00", %".184"
  %".186" = fadd double %"V_RAnkSag_z", %"WD_r_ball_z"
  %".187" = fmul double %"W_RAnkSag_02", %".186"
  %"V_0_2" = fadd double %".185", %".187"
  %".189" = fadd double %"V_RAnkSag_x", %"WD_r_ball_x"
  %".190" = fmul double %"W_RAnkSag_20", %".189"
  %".191" = fadd double %"V_RAnkSag_z", %"WD_r_ball_z"
  %".192" = fmul double %"W_RAnkSag_22", %".191"
  %"V_2_2" = fadd double %".190", %".192"
  %".194" = getelementptr inbounds double, double* %"params", i64 357
  %"dpt_r_sole_front_left_x" = load double, double* %".194"
  %".196" = fmul double %"W_RAnkSag_00", %"dpt_r_sole_front_left_x"
  %".197" = fadd double %"P_RAnkSag_x", %".196"
  %".198" = getelementptr inbounds double, double* %"params", i64 359
  %"dpt_r_sole_front_left_z" = load double, double* %".198"
  %".200" = fmul double %"W_RAnkSag_02", %"dpt_r_sole_front_left_z"
  %"PT_r_sole_front_left_x" = fadd double %".197", %".200"
  %".202" = getelementptr inbounds double, double* %"params", i64 358
  %"dpt_r_sole_front_left_y" = load double, double* %".202"
  %"PT_r_sole_front_left_y" = fadd double %"P_RKneeSag_y", %"dpt_r_sole_front_left_y"
  %".205" = fmul double %"W_RAnkSag_20", %"dpt_r_sole_front_left_x"
  %".206" = fadd double %"P_RAnkSag_z", %".205"
  %".207" = fmul double %"W_RAnkSag_22", %"dpt_r_sole_front_left_z"
  %"PT_r_sole_front_left_z" = fadd double %".206", %".207"
  %"WD_r_sole_front_left_x" = fmul double %"OM_RAnkSag_y", %"dpt_r_sole_front_left_z"
  %".210" = fsub double 0x8000000000000000, %"OM_RAnkSag_y"
  %"WD_r_sole_front_left_z" = fmul double %".210", %"dpt_r_sole_front_left_x"
  %".212" = fadd double %"V_RAnkSag_x", %"WD_r_sole_front_left_x"
  %".213" = fmul double %"W_RAnkSag_00", %".212"
  %".214" = fadd double %"V_RAnkSag_z", %"WD_r_sole_front_left_z"
  %".215" = fmul double %"W_RAnkSag_02", %".214"
  %"V_0_3" = fadd double %".213", %".215"
  %".217" = fadd double %"V_RAnkSag_x", %"WD_r_sole_front_left_x"
  %".218" = fmul double %"W_RAnkSag_20", %".217"
  %".219" = fadd double %"V_RAnkSag_z", %"WD_r_sole_front_left_z"
  %".220" = fmul double %"W_RAnkSag_22", %".219"
  %"V_2_3" = fadd double %".218", %".220"
  %".222" = getelementptr inbounds double, double* %"params", i64 360
  %"dpt_r_sole_front_right_x" = load double, double* %".222"
  %".224" = fmul double %"W_RAnkSag_00", %"dpt_r_sole_front_right_x"
  %".225" = fadd double %"P_RAnkSag_x", %".224"
  %".226" = getelementptr inbounds double, double* %"params", i64 362
  %"dpt_r_sole_front_right_z" = load double, double* %".226"
  %".228" = fmul double %"W_RAnkSag_02", %"dpt_r_sole_front_right_z"
  %"PT_r_sole_front_right_x" = fadd double %".225", %".228"
  %".230" = getelementptr inbounds double, double* %"params", i64 361
  %"dpt_r_sole_front_right_y" = load double, double* %".230"
  %"PT_r_sole_front_right_y" = fadd double %"P_RKneeSag_y", %"dpt_r_sole_front_right_y"
  %".233" = fmul double %"W_RAnkSag_20", %"dpt_r_sole_front_right_x"
  %".234" = fadd double %"P_RAnkSag_z", %".233"
  %".235" = fmul double %"W_RAnkSag_22", %"dpt_r_sole_front_right_z"
  %"PT_r_sole_front_right_z" = fadd double %".234", %".235"
  %"WD_r_sole_front_right_x" = fmul double %"OM_RAnkSag_y", %"dpt_r_sole_front_right_z"
  %".238" = fsub double 0x8000000000000000, %"OM_RAnkSag_y"
  %"WD_r_sole_front_right_z" = fmul double %".238", %"dpt_r_sole_front_right_x"
  %".240" = fadd double %"V_RAnkSag_x", %"WD_r_sole_front_right_x"
  %".241" = fmul double %"W_RAnkSag_00", %".240"
  %".242" = fadd double %"V_RAnkSag_z", %"WD_r_sole_front_right_z"
  %".243" = fmul double %"W_RAnkSag_02", %".242"
  %"V_0_4" = fadd double %".241", %".243"
  %".245" = fadd double %"V_RAnkSag_x", %"WD_r_sole_front_right_x"
  %".246" = fmul double %"W_RAnkSag_20", %".245"
  %".247" = fadd double %"V_RAnkSag_z", %"WD_r_sole_front_right_z"
  %".248" = fmul double %"W_RAnkSag_22", %".247"
  %"V_2_4" = fadd double %".246", %".248"
  %".250" = getelementptr inbounds double, double* %"params", i64 363
  %"dpt_r_sole_back_left_x" = load double, double* %".250"
  %".252" = fmul double %"W_RAnkSag_00", %"dpt_r_sole_back_left_x"
  %".253" = fadd double %"P_RAnkSag_x", %".252"
  %".254" = getelementptr inbounds double, double* %"params", i64 365
  %"dpt_r_sole_back_left_z" = load double, double* %".254"
  %".256" = fmul double %"W_RAnkSag_02", %"dpt_r_sole_back_left_z"
  %"PT_r_sole_back_left_x" = fadd double %".253", %".256"
  %".258" = getelementptr inbounds double, double* %"params", i64 364
  %"dpt_r_sole_back_left_y" = load double, double* %".258"
  %"PT_r_sole_back_left_y" = fadd double %"P_RKneeSag_y", %"dpt_r_sole_back_left_y"
  %".261" = fmul double %"W_RAnkSag_20", %"dpt_r_sole_back_left_x"
  %".262" = fadd double %"P_RAnkSag_z", %".261"
  %".263" = fmul double %"W_RAnkSag_22", %"dpt_r_sole_back_left_z"
  %"PT_r_sole_back_left_z" = fadd double %".262", %".263"
  %"WD_r_sole_back_left_x" = fmul double %"OM_RAnkSag_y", %"dpt_r_sole_back_left_z"
  %".266" = fsub double 0x8000000000000000, %"OM_RAnkSag_y"
  %"WD_r_sole_back_left_z" = fmul double %".266", %"dpt_r_sole_back_left_x"
  %".268" = fadd double %"V_RAnkSag_x", %"WD_r_sole_back_left_x"
  %".269" = fmul double %"W_RAnkSag_00", %".268"
  %".270" = fadd double %"V_RAnkSag_z", %"WD_r_sole_back_left_z"
  %".271" = fmul double %"W_RAnkSag_02", %".270"
  %"V_0_5" = fadd double %".269", %".271"
  %".273" = fadd double %"V_RAnkSag_x", %"WD_r_sole_back_left_x"
  %".274" = fmul double %"W_RAnkSag_20", %".273"
  %".275" = fadd double %"V_RAnkSag_z", %"WD_r_sole_back_left_z"
  %".276" = fmul double %"W_RAnkSag_22", %".275"
  %"V_2_5" = fadd double %".274", %".276"
  %".278" = getelementptr inbounds double, double* %"params", i64 366
  %"dpt_r_sole_back_right_x" = load double, double* %".278"
  %".280" = fmul double %"W_RAnkSag_00", %"dpt_r_sole_back_right_x"
  %".281" = fadd double %"P_RAnkSag_x", %".280"
  %".282" = getelementptr inbounds double, double* %"params", i64 368
  %"dpt_r_sole_back_right_z" = load double, double* %".282"
  %".284" = fmul double %"W_RAnkSag_02", %"dpt_r_sole_back_right_z"
  %"PT_r_sole_back_right_x" = fadd double %".281", %".284"
  %".286" = getelementptr inbounds double, double* %"params", i64 367
  %"dpt_r_sole_back_right_y" = load double, double* %".286"
  %"PT_r_sole_back_right_y" = fadd double %"P_RKneeSag_y", %"dpt_r_sole_back_right_y"
  %".289" = fmul double %"W_RAnkSag_20", %"dpt_r_sole_back_right_x"
  %".290" = fadd double %"P_RAnkSag_z", %".289"
  %".291" = fmul double %"W_RAnkSag_22", %"dpt_r_sole_back_right_z"
  %"PT_r_sole_back_right_z" = fadd double %".290", %".291"
  %"WD_r_sole_back_right_x" = fmul double %"OM_RAnkSag_y", %"dpt_r_sole_back_right_z"
  %".294" = fsub double 0x8000000000000000, %"OM_RAnkSag_y"
  %"WD_r_sole_back_right_z" = fmul double %".294", %"dpt_r_sole_back_right_x"
  %".296" = fadd double %"V_RAnkSag_x", %"WD_r_sole_back_right_x"
  %".297" = fmul double %"W_RAnkSag_00", %".296"
  %".298" = fadd double %"V_RAnkSag_z", %"WD_r_sole_back_right_z"
  %".299" = fmul double %"W_RAnkSag_02", %".298"
  %"V_0_6" = fadd double %".297", %".299"
  %".301" = fadd double %"V_RAnkSag_x", %"WD_r_sole_back_right_x"
  %".302" = fmul double %"W_RAnkSag_20", %".301"
  %".303" = fadd double %"V_RAnkSag_z", %"WD_r_sole_back_right_z"
  %".304" = fmul double %"W_RAnkSag_22", %".303"
  %"V_2_6" = fadd double %".302", %".304"
  %".306" = getelementptr inbounds double, double* %"params", i64 371
  %"dpt_r_sole_z" = load double, double* %".306"
  %".308" = fmul double %"W_RAnkSag_02", %"dpt_r_sole_z"
  %"PT_r_sole_x" = fadd double %"P_RAnkSag_x", %".308"
  %".310" = fmul double %"W_RAnkSag_22", %"dpt_r_sole_z"
  %"PT_r_sole_z" = fadd double %"P_RAnkSag_z", %".310"
  %"WD_r_sole_x" = fmul double %"OM_RAnkSag_y", %"dpt_r_sole_z"
  %".313" = fmul double %"V_RAnkSag_z", %"W_RAnkSag_02"
  %".314" = fadd double %"V_RAnkSag_x", %"WD_r_sole_x"
  %".315" = fmul double %"W_RAnkSag_00", %".314"
  %"V_0_7" = fadd double %".313", %".315"
  %".317" = fmul double %"V_RAnkSag_z", %"W_RAnkSag_22"
  %".318" = fadd double %"V_RAnkSag_x", %"WD_r_sole_x"
  %".319" = fmul double %"W_RAnkSag_20", %".318"
  %"V_2_7" = fadd double %".317", %".319"
  %".321" = getelementptr inbounds double, double* %"params", i64 374
  %"dpt_r_leg_ft_z" = load double, double* %".321"
  %".323" = fmul double %"W_RAnkSag_02", %"dpt_r_leg_ft_z"
  %"PT_r_leg_ft_x" = fadd double %"P_RAnkSag_x", %".323"
  %".325" = fmul double %"W_RAnkSag_22", %"dpt_r_leg_ft_z"
  %"PT_r_leg_ft_z" = fadd double %"P_RAnkSag_z", %".325"
  %"WD_r_leg_ft_x" = fmul double %"OM_RAnkSag_y", %"dpt_r_leg_ft_z"
  %".328" = fmul double %"V_RAnkSag_z", %"W_RAnkSag_02"
  %".329" = fadd double %"V_RAnkSag_x", %"WD_r_leg_ft_x"
  %".330" = fmul double %"W_RAnkSag_00", %".329"
  %"V_0_8" = fadd double %".328", %".330"
  %".332" = fmul double %"V_RAnkSag_z", %"W_RAnkSag_22"
  %".333" = fadd double %"V_RAnkSag_x", %"WD_r_leg_ft_x"
  %".334" = fmul double %"W_RAnkSag_20", %".333"
  %"V_2_8" = fadd double %".332", %".334"
  %".336" = fmul double %"V_RAnkSag_x", %"W_RAnkSag_00"
  %".337" = fmul double %"V_RAnkSag_z", %"W_RAnkSag_02"
  %"V_0_9" = fadd double %".336", %".337"
  %".339" = fmul double %"V_RAnkSag_x", %"W_RAnkSag_20"
  %".340" = fmul double %"V_RAnkSag_z", %"W_RAnkSag_22"
  %"V_2_9" = fadd double %".339", %".340"
  %".342" = getelementptr inbounds double, double* %"q", i64 6
  %".343" = load double, double* %".342"
  %"C_LHipSag" = call double @"llvm.cos.f64"(double %".343")
  %".345" = fmul double %"C_FB_R2", %"C_LHipSag"
  %".346" = getelementptr inbounds double, double* %"q", i64 6
  %".347" = load double, double* %".346"
  %"S_LHipSag" = call double @"llvm.sin.f64"(double %".347")
  %".349" = fmul double %"S_FB_R2", %"S_LHipSag"
  %"W_LHipSag_00" = fsub double %".345", %".349"
  %".351" = fmul double %"C_FB_R2", %"S_LHipSag"
  %".352" = fmul double %"C_LHipSag", %"S_FB_R2"
  %"W_LHipSag_02" = fadd double %".351", %".352"
  %".354" = getelementptr inbounds double, double* %"q", i64 7
  %".355" = load double, double* %".354"
  %"C_LKneeSag" = call double @"llvm.cos.f64"(double %".355")
  %".357" = fmul double %"C_LKneeSag", %"W_LHipSag_00"
  %".358" = getelementptr inbounds double, double* %"q", i64 7
  %".359" = load double, double* %".358"
  %"S_LKneeSag" = call double @"llvm.sin.f64"(double %".359")
  %".361" = fmul double %"S_LKneeSag", %"W_LHipSag_02"
  %"W_LKneeSag_00" = fsub double %".357", %".361"
  %".363" = fmul double %"C_LKneeSag", %"W_LHipSag_02"
  %".364" = fmul double %"S_LKneeSag", %"W_LHipSag_00"
  %"W_LKneeSag_02" = fadd double %".363", %".364"
  %".366" = getelementptr inbounds double, double* %"q", i64 8
  %".367" = load double, double* %".366"
  %"C_LAnkSag" = call double @"llvm.cos.f64"(double %".367")
  %".369" = fmul double %"C_LAnkSag", %"W_LKneeSag_00"
  %".370" = getelementptr inbounds double, double* %"q", i64 8
  %".371" = load double, double* %".370"
  %"S_LAnkSag" = call double @"llvm.sin.f64"(double %".371")
  %".373" = fmul double %"S_LAnkSag", %"W_LKneeSag_02"
  %"W_LAnkSag_00" = fsub double %".369", %".373"
  %".375" = fmul double %"C_LAnkSag", %"W_LKneeSag_02"
  %".376" = fmul double %"S_LAnkSag", %"W_LKneeSag_00"
  %"W_LAnkSag_02" = fadd double %".375", %".376"
  %".378" = getelementptr inbounds double, double* %"params", i64 132
  %"d_LLowLeg_z" = load double, double* %".378"
  %".380" = getelementptr inbounds double, double* %"params", i64 119
  %"d_LThighLowLeg_z" = load double, double* %".380"
  %".382" = fadd double %"d_LLowLeg_z", %"d_LThighLowLeg_z"
  %".383" = fmul double %"W_LHipSag_02", %".382"
  %"P_LKneeSag_x" = fadd double %"q_FB_T1", %".383"
  %".385" = getelementptr inbounds double, double* %"params", i64 145
  %"d_LFootmot_z" = load double, double* %".385"
  %".387" = fmul double %"W_LKneeSag_02", %"d_LFootmot_z"
  %"P_LAnkSag_x" = fadd double %"P_LKneeSag_x", %".387"
  %".389" = getelementptr inbounds double, double* %"params", i64 378
  %"dpt_l_heel_x" = load double, double* %".389"
  %".391" = fmul double %"W_LAnkSag_00", %"dpt_l_heel_x"
  %".392" = fadd double %"P_LAnkSag_x", %".391"
  %".393" = getelementptr inbounds double, double* %"params", i64 380
  %"dpt_l_heel_z" = load double, double* %".393"
  %".395" = fmul double %"W_LAnkSag_02", %"dpt_l_heel_z"
  %"PT_l_heel_x" = fadd double %".392", %".395"
  %".397" = getelementptr inbounds double, double* %"params", i64 92
  %"d_LHipMot_y" = load double, double* %".397"
  %".399" = getelementptr inbounds double, double* %"params", i64 105
  %"d_LThighUpLeg_y" = load double, double* %".399"
  %"P_LKneeSag_y" = fadd double %"d_LHipMot_y", %"d_LThighUpLeg_y"
  %".402" = fsub double 0x8000000000000000, %"C_FB_R2"
  %".403" = fmul double %".402", %"S_LHipSag"
  %".404" = fmul double %"C_LHipSag", %"S_FB_R2"
  %"W_LHipSag_20" = fsub double %".403", %".404"
  %".406" = fmul double %"C_FB_R2", %"C_LHipSag"
  %".407" = fmul double %"S_FB_R2", %"S_LHipSag"
  %"W_LHipSag_22" = fsub double %".406", %".407"
  %".409" = fmul double %"C_LKneeSag", %"W_LHipSag_20"
  %".410" = fmul double %"S_LKneeSag", %"W_LHipSag_22"
  %"W_LKneeSag_20" = fsub double %".409", %".410"
  %".412" = fmul double %"C_LKneeSag", %"W_LHipSag_22"
  %".413" = fmul double %"S_LKneeSag", %"W_LHipSag_20"
  %"W_LKneeSag_22" = fadd double %".412", %".413"
  %".415" = fmul double %"C_LAnkSag", %"W_LKneeSag_20"
  %".416" = fmul double %"S_LAnkSag", %"W_LKneeSag_22"
  %"W_LAnkSag_20" = fsub double %".415", %".416"
  %".418" = fmul double %"C_LAnkSag", %"W_LKneeSag_22"
  %".419" = fmul double %"S_LAnkSag", %"W_LKneeSag_20"
  %"W_LAnkSag_22" = fadd double %".418", %".419"
  %".421" = fadd double %"d_LLowLeg_z", %"d_LThighLowLeg_z"
  %".422" = fmul double %"W_LHipSag_22", %".421"
  %"P_LKneeSag_z" = fadd double %"q_FB_T3", %".422"
  %".424" = fmul double %"W_LKneeSag_22", %"d_LFootmot_z"
  %"P_LAnkSag_z" = fadd double %"P_LKneeSag_z", %".424"
  %".426" = fmul double %"W_LAnkSag_20", %"dpt_l_heel_x"
  %".427" = fadd double %"P_LAnkSag_z", %".426"
  %".428" = fmul double %"W_LAnkSag_22", %"dpt_l_heel_z"
  %"PT_l_heel_z" = fadd double %".427", %".428"
  %".430" = getelementptr inbounds double, double* %"qd", i64 6
  %"qd_LHipSag" = load double, double* %".430"
  %"OM_LHipSag_y" = fadd double %"qd_FB_R2", %"qd_LHipSag"
  %".433" = getelementptr inbounds double, double* %"qd", i64 7
  %"qd_LKneeSag" = load double, double* %".433"
  %"OM_LKneeSag_y" = fadd double %"OM_LHipSag_y", %"qd_LKneeSag"
  %".436" = fmul double %"C_LHipSag", %"V_FB_R2_x"
  %".437" = fmul double %"S_LHipSag", %"V_FB_R2_z"
  %"V_LHipSag_x" = fsub double %".436", %".437"
  %".439" = fmul double %"C_LHipSag", %"V_FB_R2_z"
  %".440" = fmul double %"S_LHipSag", %"V_FB_R2_x"
  %"V_LHipSag_z" = fadd double %".439", %".440"
  %".442" = fadd double %"d_LLowLeg_z", %"d_LThighLowLeg_z"
  %".443" = fmul double %"OM_LHipSag_y", %".442"
  %".444" = fadd double %"V_LHipSag_x", %".443"
  %".445" = fmul double %"C_LKneeSag", %".444"
  %".446" = fmul double %"S_LKneeSag", %"V_LHipSag_z"
  %"V_LKneeSag_x" = fsub double %".445", %".446"
  %".448" = fmul double %"C_LKneeSag", %"V_LHipSag_z"
  %".449" = fadd double %"d_LLowLeg_z", %"d_LThighLowLeg_z"
  %".450" = fmul double %"OM_LHipSag_y", %".449"
  %".451" = fadd double %"V_LHipSag_x", %".450"
  %".452" = fmul double %"S_LKneeSag", %".451"
  %"V_LKneeSag_z" = fadd double %".448", %".452"
  %".454" = fmul double %"OM_LKneeSag_y", %"d_LFootmot_z"
  %".455" = fadd double %"V_LKneeSag_x", %".454"
  %".456" = fmul double %"C_LAnkSag", %".455"
  %".457" = fmul double %"S_LAnkSag", %"V_LKneeSag_z"
  %"V_LAnkSag_x" = fsub double %".456", %".457"
  %".459" = fmul double %"C_LAnkSag", %"V_LKneeSag_z"
  %".460" = fmul double %"OM_LKneeSag_y", %"d_LFootmot_z"
  %".461" = fadd double %"V_LKneeSag_x", %".460"
  %".462" = fmul double %"S_LAnkSag", %".461"
  %"V_LAnkSag_z" = fadd double %".459", %".462"
  %".464" = getelementptr inbounds double, double* %"qd", i64 8
  %"qd_LAnkSag" = load double, double* %".464"
  %"OM_LAnkSag_y" = fadd double %"OM_LKneeSag_y", %"qd_LAnkSag"
  %"WD_l_heel_x" = fmul double %"OM_LAnkSag_y", %"dpt_l_heel_z"
  %".468" = fsub double 0x8000000000000000, %"OM_LAnkSag_y"
  %"WD_l_heel_z" = fmul double %".468", %"dpt_l_heel_x"
  %".470" = fadd double %"V_LAnkSag_x", %"WD_l_heel_x"
  %".471" = fmul double %"W_LAnkSag_00", %".470"
  %".472" = fadd double %"V_LAnkSag_z", %"WD_l_heel_z"
  %".473" = fmul double %"W_LAnkSag_02", %".472"
  %"V_0_10" = fadd double %".471", %".473"
  %".475" = fadd double %"V_LAnkSag_x", %"WD_l_heel_x"
  %".476" = fmul double %"W_LAnkSag_20", %".475"
  %".477" = fadd double %"V_LAnkSag_z", %"WD_l_heel_z"
  %".478" = fmul double %"W_LAnkSag_22", %".477"
  %"V_2_10" = fadd double %".476", %".478"
  %".480" = getelementptr inbounds double, double* %"params", i64 381
  %"dpt_l_ball_x" = load double, double* %".480"
  %".482" = fmul double %"W_LAnkSag_00", %"dpt_l_ball_x"
  %".483" = fadd double %"P_LAnkSag_x", %".482"
  %".484" = getelementptr inbounds double, double* %"params", i64 383
  %"dpt_l_ball_z" = load double, double* %".484"
  %".486" = fmul double %"W_LAnkSag_02", %"dpt_l_ball_z"
  %"PT_l_ball_x" = fadd double %".483", %".486"
  %".488" = fmul double %"W_LAnkSag_20", %"dpt_l_ball_x"
  %".489" = fadd double %"P_LAnkSag_z", %".488"
  %".490" = fmul double %"W_LAnkSag_22", %"dpt_l_ball_z"
  %"PT_l_ball_z" = fadd double %".489", %".490"
  %"WD_l_ball_x" = fmul double %"OM_LAnkSag_y", %"dpt_l_ball_z"
  %".493" = fsub double 0x8000000000000000, %"OM_LAnkSag_y"
  %"WD_l_ball_z" = fmul double %".493", %"dpt_l_ball_x"
  %".495" = fadd double %"V_LAnkSag_x", %"WD_l_ball_x"
  %".496" = fmul double %"W_LAnkSag_00", %".495"
  %".497" = fadd double %"V_LAnkSag_z", %"WD_l_ball_z"
  %".498" = fmul double %"W_LAnkSag_02", %".497"
  %"V_0_11" = fadd double %".496", %".498"
  %".500" = fadd double %"V_LAnkSag_x", %"WD_l_ball_x"
  %".501" = fmul double %"W_LAnkSag_20", %".500"
  %".502" = fadd double %"V_LAnkSag_z", %"WD_l_ball_z"
  %".503" = fmul double %"W_LAnkSag_22", %".502"
  %"V_2_11" = fadd double %".501", %".503"
  %".505" = getelementptr inbounds double, double* %"params", i64 384
  %"dpt_l_sole_front_left_x" = load double, double* %".505"
  %".507" = fmul double %"W_LAnkSag_00", %"dpt_l_sole_front_left_x"
  %".508" = fadd double %"P_LAnkSag_x", %".507"
  %".509" = getelementptr inbounds double, double* %"params", i64 386
  %"dpt_l_sole_front_left_z" = load double, double* %".509"
  %".511" = fmul double %"W_LAnkSag_02", %"dpt_l_sole_front_left_z"
  %"PT_l_sole_front_left_x" = fadd double %".508", %".511"
  %".513" = getelementptr inbounds double, double* %"params", i64 385
  %"dpt_l_sole_front_left_y" = load double, double* %".513"
  %"PT_l_sole_front_left_y" = fadd double %"P_LKneeSag_y", %"dpt_l_sole_front_left_y"
  %".516" = fmul double %"W_LAnkSag_20", %"dpt_l_sole_front_left_x"
  %".517" = fadd double %"P_LAnkSag_z", %".516"
  %".518" = fmul double %"W_LAnkSag_22", %"dpt_l_sole_front_left_z"
  %"PT_l_sole_front_left_z" = fadd double %".517", %".518"
  %"WD_l_sole_front_left_x" = fmul double %"OM_LAnkSag_y", %"dpt_l_sole_front_left_z"
  %".521" = fsub double 0x8000000000000000, %"OM_LAnkSag_y"
  %"WD_l_sole_front_left_z" = fmul double %".521", %"dpt_l_sole_front_left_x"
  %".523" = fadd double %"V_LAnkSag_x", %"WD_l_sole_front_left_x"
  %".524" = fmul double %"W_LAnkSag_00", %".523"
  %".525" = fadd double %"V_LAnkSag_z", %"WD_l_sole_front_left_z"
  %".526" = fmul double %"W_LAnkSag_02", %".525"
  %"V_0_12" = fadd double %".524", %".526"
  %".528" = fadd double %"V_LAnkSag_x", %"WD_l_sole_front_left_x"
  %".529" = fmul double %"W_LAnkSag_20", %".528"
  %".530" = fadd double %"V_LAnkSag_z", %"WD_l_sole_front_left_z"
  %".531" = fmul double %"W_LAnkSag_22", %".530"
  %"V_2_12" = fadd double %".529", %".531"
  %".533" = getelementptr inbounds double, double* %"params", i64 387
  %"dpt_l_sole_front_right_x" = load double, double* %".533"
  %".535" = fmul double %"W_LAnkSag_00", %"dpt_l_sole_front_right_x"
  %".536" = fadd double %"P_LAnkSag_x", %".535"
  %".537" = getelementptr inbounds double, double* %"params", i64 389
  %"dpt_l_sole_front_right_z" = load double, double* %".537"
  %".539" = fmul double %"W_LAnkSag_02", %"dpt_l_sole_front_right_z"
  %"PT_l_sole_front_right_x" = fadd double %".536", %".539"
  %".541" = getelementptr inbounds double, double* %"params", i64 388
  %"dpt_l_sole_front_right_y" = load double, double* %".541"
  %"PT_l_sole_front_right_y" = fadd double %"P_LKneeSag_y", %"dpt_l_sole_front_right_y"
  %".544" = fmul double %"W_LAnkSag_20", %"dpt_l_sole_front_right_x"
  %".545" = fadd double %"P_LAnkSag_z", %".544"
  %".546" = fmul double %"W_LAnkSag_22", %"dpt_l_sole_front_right_z"
  %"PT_l_sole_front_right_z" = fadd double %".545", %".546"
  %"WD_l_sole_front_right_x" = fmul double %"OM_LAnkSag_y", %"dpt_l_sole_front_right_z"
  %".549" = fsub double 0x8000000000000000, %"OM_LAnkSag_y"
  %"WD_l_sole_front_right_z" = fmul double %".549", %"dpt_l_sole_front_right_x"
  %".551" = fadd double %"V_LAnkSag_x", %"WD_l_sole_front_right_x"
  %".552" = fmul double %"W_LAnkSag_00", %".551"
  %".553" = fadd double %"V_LAnkSag_z", %"WD_l_sole_front_right_z"
  %".554" = fmul double %"W_LAnkSag_02", %".553"
  %"V_0_13" = fadd double %".552", %".554"
  %".556" = fadd double %"V_LAnkSag_x", %"WD_l_sole_front_right_x"
  %".557" = fmul double %"W_LAnkSag_20", %".556"
  %".558" = fadd double %"V_LAnkSag_z", %"WD_l_sole_front_right_z"
  %".559" = fmul double %"W_LAnkSag_22", %".558"
  %"V_2_13" = fadd double %".557", %".559"
  %".561" = getelementptr inbounds double, double* %"params", i64 390
  %"dpt_l_sole_back_left_x" = load double, double* %".561"
  %".563" = fmul double %"W_LAnkSag_00", %"dpt_l_sole_back_left_x"
  %".564" = fadd double %"P_LAnkSag_x", %".563"
  %".565" = getelementptr inbounds double, double* %"params", i64 392
  %"dpt_l_sole_back_left_z" = load double, double* %".565"
  %".567" = fmul double %"W_LAnkSag_02", %"dpt_l_sole_back_left_z"
  %"PT_l_sole_back_left_x" = fadd double %".564", %".567"
  %".569" = getelementptr inbounds double, double* %"params", i64 391
  %"dpt_l_sole_back_left_y" = load double, double* %".569"
  %"PT_l_sole_back_left_y" = fadd double %"P_LKneeSag_y", %"dpt_l_sole_back_left_y"
  %".572" = fmul double %"W_LAnkSag_20", %"dpt_l_sole_back_left_x"
  %".573" = fadd double %"P_LAnkSag_z", %".572"
  %".574" = fmul double %"W_LAnkSag_22", %"dpt_l_sole_back_left_z"
  %"PT_l_sole_back_left_z" = fadd double %".573", %".574"
  %"WD_l_sole_back_left_x" = fmul double %"OM_LAnkSag_y", %"dpt_l_sole_back_left_z"
  %".577" = fsub double 0x8000000000000000, %"OM_LAnkSag_y"
  %"WD_l_sole_back_left_z" = fmul double %".577", %"dpt_l_sole_back_left_x"
  %".579" = fadd double %"V_LAnkSag_x", %"WD_l_sole_back_left_x"
  %".580" = fmul double %"W_LAnkSag_00", %".579"
  %".581" = fadd double %"V_LAnkSag_z", %"WD_l_sole_back_left_z"
  %".582" = fmul double %"W_LAnkSag_02", %".581"
  %"V_0_14" = fadd double %".580", %".582"
  %".584" = fadd double %"V_LAnkSag_x", %"WD_l_sole_back_left_x"
  %".585" = fmul double %"W_LAnkSag_20", %".584"
  %".586" = fadd double %"V_LAnkSag_z", %"WD_l_sole_back_left_z"
  %".587" = fmul double %"W_LAnkSag_22", %".586"
  %"V_2_14" = fadd double %".585", %".587"
  %".589" = getelementptr inbounds double, double* %"params", i64 393
  %"dpt_l_sole_back_right_x" = load double, double* %".589"
  %".591" = fmul double %"W_LAnkSag_00", %"dpt_l_sole_back_right_x"
  %".592" = fadd double %"P_LAnkSag_x", %".591"
  %".593" = getelementptr inbounds double, double* %"params", i64 395
  %"dpt_l_sole_back_right_z" = load double, double* %".593"
  %".595" = fmul double %"W_LAnkSag_02", %"dpt_l_sole_back_right_z"
  %"PT_l_sole_back_right_x" = fadd double %".592", %".595"
  %".597" = getelementptr inbounds double, double* %"params", i64 394
  %"dpt_l_sole_back_right_y" = load double, double* %".597"
  %"PT_l_sole_back_right_y" = fadd double %"P_LKneeSag_y", %"dpt_l_sole_back_right_y"
  %".600" = fmul double %"W_LAnkSag_20", %"dpt_l_sole_back_right_x"
  %".601" = fadd double %"P_LAnkSag_z", %".600"
  %".602" = fmul double %"W_LAnkSag_22", %"dpt_l_sole_back_right_z"
  %"PT_l_sole_back_right_z" = fadd double %".601", %".602"
  %"WD_l_sole_back_right_x" = fmul double %"OM_LAnkSag_y", %"dpt_l_sole_back_right_z"
  %".605" = fsub double 0x8000000000000000, %"OM_LAnkSag_y"
  %"WD_l_sole_back_right_z" = fmul double %".605", %"dpt_l_sole_back_right_x"
  %".607" = fadd double %"V_LAnkSag_x", %"WD_l_sole_back_right_x"
  %".608" = fmul double %"W_LAnkSag_00", %".607"
  %".609" = fadd double %"V_LAnkSag_z", %"WD_l_sole_back_right_z"
  %".610" = fmul double %"W_LAnkSag_02", %".609"
  %"V_0_15" = fadd double %".608", %".610"
  %".612" = fadd double %"V_LAnkSag_x", %"WD_l_sole_back_right_x"
  %".613" = fmul double %"W_LAnkSag_20", %".612"
  %".614" = fadd double %"V_LAnkSag_z", %"WD_l_sole_back_right_z"
  %".615" = fmul double %"W_LAnkSag_22", %".614"
  %"V_2_15" = fadd double %".613", %".615"
  %".617" = getelementptr inbounds double, double* %"params", i64 398
  %"dpt_l_sole_z" = load double, double* %".617"
  %".619" = fmul double %"W_LAnkSag_02", %"dpt_l_sole_z"
  %"PT_l_sole_x" = fadd double %"P_LAnkSag_x", %".619"
  %".621" = fmul double %"W_LAnkSag_22", %"dpt_l_sole_z"
  %"PT_l_sole_z" = fadd double %"P_LAnkSag_z", %".621"
  %"WD_l_sole_x" = fmul double %"OM_LAnkSag_y", %"dpt_l_sole_z"
  %".624" = fmul double %"V_LAnkSag_z", %"W_LAnkSag_02"
  %".625" = fadd double %"V_LAnkSag_x", %"WD_l_sole_x"
  %".626" = fmul double %"W_LAnkSag_00", %".625"
  %"V_0_16" = fadd double %".624", %".626"
  %".628" = fmul double %"V_LAnkSag_z", %"W_LAnkSag_22"
  %".629" = fadd double %"V_LAnkSag_x", %"WD_l_sole_x"
  %".630" = fmul double %"W_LAnkSag_20", %".629"
  %"V_2_16" = fadd double %".628", %".630"
  %".632" = getelementptr inbounds double, double* %"params", i64 401
  %"dpt_l_leg_ft_z" = load double, double* %".632"
  %".634" = fmul double %"W_LAnkSag_02", %"dpt_l_leg_ft_z"
  %"PT_l_leg_ft_x" = fadd double %"P_LAnkSag_x", %".634"
  %".636" = fmul double %"W_LAnkSag_22", %"dpt_l_leg_ft_z"
  %"PT_l_leg_ft_z" = fadd double %"P_LAnkSag_z", %".636"
  %"WD_l_leg_ft_x" = fmul double %"OM_LAnkSag_y", %"dpt_l_leg_ft_z"
  %".639" = fmul double %"V_LAnkSag_z", %"W_LAnkSag_02"
  %".640" = fadd double %"V_LAnkSag_x", %"WD_l_leg_ft_x"
  %".641" = fmul double %"W_LAnkSag_00", %".640"
  %"V_0_17" = fadd double %".639", %".641"
  %".643" = fmul double %"V_LAnkSag_z", %"W_LAnkSag_22"
  %".644" = fadd double %"V_LAnkSag_x", %"WD_l_leg_ft_x"
  %".645" = fmul double %"W_LAnkSag_20", %".644"
  %"V_2_17" = fadd double %".643", %".645"
  %".647" = fmul double %"V_LAnkSag_x", %"W_LAnkSag_00"
  %".648" = fmul double %"V_LAnkSag_z", %"W_LAnkSag_02"
  %"V_0_18" = fadd double %".647", %".648"
  %".650" = fmul double %"V_LAnkSag_x", %"W_LAnkSag_20"
  %".651" = fmul double %"V_LAnkSag_z", %"W_LAnkSag_22"
  %"V_2_18" = fadd double %".650", %".651"
  %"PT_r_hip_y" = fadd double %"d_RHipMot_y", %"d_RThighUpLeg_y"
  %".654" = fmul double %"V_RHipSag_x", %"W_RHipSag_00"
  %".655" = fmul double %"V_RHipSag_z", %"W_RHipSag_02"
  %"V_0_19" = fadd double %".654", %".655"
  %".657" = fmul double %"V_RHipSag_x", %"W_RHipSag_20"
  %".658" = fmul double %"V_RHipSag_z", %"W_RHipSag_22"
  %"V_2_19" = fadd double %".657", %".658"
  %"PT_l_hip_y" = fadd double %"d_LHipMot_y", %"d_LThighUpLeg_y"
  %".661" = fmul double %"V_LHipSag_x", %"W_LHipSag_00"
  %".662" = fmul double %"V_LHipSag_z", %"W_LHipSag_02"
  %"V_0_20" = fadd double %".661", %".662"
  %".664" = fmul double %"V_LHipSag_x", %"W_LHipSag_20"
  %".665" = fmul double %"V_LHipSag_z", %"W_LHipSag_22"
  %"V_2_20" = fadd double %".664", %".665"
  %".667" = fmul double %"C_FB_R2", %"V_FB_R2_x"
  %".668" = fmul double %"S_FB_R2", %"V_FB_R2_z"
  %"V_0_21" = fadd double %".667", %".668"
  %".670" = fmul double %"C_FB_R2", %"V_FB_R2_z"
  %".671" = fmul double %"S_FB_R2", %"V_FB_R2_x"
  %"V_2_21" = fsub double %".670", %".671"
  %".673" = getelementptr inbounds double, double* %"params", i64 312
  %"d_imu_link_x" = load double, double* %".673"
  %".675" = fmul double %"C_FB_R2", %"d_imu_link_x"
  %".676" = fadd double %"q_FB_T1", %".675"
  %".677" = getelementptr inbounds double, double* %"params", i64 314
  %"d_imu_link_z" = load double, double* %".677"
  %".679" = fmul double %"S_FB_R2", %"d_imu_link_z"
  %"PT_imu_x" = fadd double %".676", %".679"
  %".681" = fmul double %"C_FB_R2", %"d_imu_link_z"
  %".682" = fadd double %"q_FB_T3", %".681"
  %".683" = fmul double %"S_FB_R2", %"d_imu_link_x"
  %"PT_imu_z" = fsub double %".682", %".683"
  %"WD_imu_x" = fmul double %"d_imu_link_z", %"qd_FB_R2"
  %".686" = fsub double 0x8000000000000000, %"d_imu_link_x"
  %"WD_imu_z" = fmul double %".686", %"qd_FB_R2"
  %".688" = fadd double %"V_FB_R2_x", %"WD_imu_x"
  %".689" = fmul double %"C_FB_R2", %".688"
  %".690" = fadd double %"V_FB_R2_z", %"WD_imu_z"
  %".691" = fmul double %"S_FB_R2", %".690"
  %"V_0_22" = fadd double %".689", %".691"
  %".693" = fadd double %"V_FB_R2_z", %"WD_imu_z"
  %".694" = fmul double %"C_FB_R2", %".693"
  %".695" = fadd double %"V_FB_R2_x", %"WD_imu_x"
  %".696" = fmul double %"S_FB_R2", %".695"
  %"V_2_22" = fsub double %".694", %".696"
  %".698" = getelementptr inbounds double, double* %"params", i64 169
  %"d_DWL_x" = load double, double* %".698"
  %".700" = getelementptr inbounds double, double* %"params", i64 417
  %"dpt_trunk_com_x" = load double, double* %".700"
  %"d_trunk_com_x" = fadd double %"d_DWL_x", %"dpt_trunk_com_x"
  %".703" = getelementptr inbounds double, double* %"params", i64 171
  %"d_DWL_z" = load double, double* %".703"
  %".705" = getelementptr inbounds double, double* %"params", i64 197
  %"d_DWYTorso_z" = load double, double* %".705"
  %".707" = fadd double %"d_DWL_z", %"d_DWYTorso_z"
  %".708" = getelementptr inbounds double, double* %"params", i64 419
  %"dpt_trunk_com_z" = load double, double* %".708"
  %"d_trunk_com_z" = fadd double %".707", %"dpt_trunk_com_z"
  %".711" = fmul double %"C_FB_R2", %"d_trunk_com_x"
  %".712" = fadd double %"q_FB_T1", %".711"
  %".713" = fmul double %"S_FB_R2", %"d_trunk_com_z"
  %"PT_trunk_com_x" = fadd double %".712", %".713"
  %".715" = fmul double %"C_FB_R2", %"d_trunk_com_z"
  %".716" = fadd double %"q_FB_T3", %".715"
  %".717" = fmul double %"S_FB_R2", %"d_trunk_com_x"
  %"PT_trunk_com_z" = fsub double %".716", %".717"
  %"WD_trunk_com_x" = fmul double %"d_trunk_com_z", %"qd_FB_R2"
  %".720" = fsub double 0x8000000000000000, %"d_trunk_com_x"
  %"WD_trunk_com_z" = fmul double %".720", %"qd_FB_R2"
  %".722" = fadd double %"V_FB_R2_x", %"WD_trunk_com_x"
  %".723" = fmul double %"C_FB_R2", %".722"
  %".724" = fadd double %"V_FB_R2_z", %"WD_trunk_com_z"
  %".725" = fmul double %"S_FB_R2", %".724"
  %"V_0_23" = fadd double %".723", %".725"
  %".727" = fadd double %"V_FB_R2_z", %"WD_trunk_com_z"
  %".728" = fmul double %"C_FB_R2", %".727"
  %".729" = fadd double %"V_FB_R2_x", %"WD_trunk_com_x"
  %".730" = fmul double %"S_FB_R2", %".729"
  %"V_2_23" = fsub double %".728", %".730"
  %".732" = getelementptr inbounds double, double* %"params", i64 420
  %"dpt_r_neck_x" = load double, double* %".732"
  %"d_r_neck_x" = fadd double %"d_DWL_x", %"dpt_r_neck_x"
  %".735" = fadd double %"d_DWL_z", %"d_DWYTorso_z"
  %".736" = getelementptr inbounds double, double* %"params", i64 422
  %"dpt_r_neck_z" = load double, double* %".736"
  %"d_r_neck_z" = fadd double %".735", %"dpt_r_neck_z"
  %".739" = fmul double %"C_FB_R2", %"d_r_neck_x"
  %".740" = fadd double %"q_FB_T1", %".739"
  %".741" = fmul double %"S_FB_R2", %"d_r_neck_z"
  %"PT_r_neck_x" = fadd double %".740", %".741"
  %".743" = fmul double %"C_FB_R2", %"d_r_neck_z"
  %".744" = fadd double %"q_FB_T3", %".743"
  %".745" = fmul double %"S_FB_R2", %"d_r_neck_x"
  %"PT_r_neck_z" = fsub double %".744", %".745"
  %"WD_r_neck_x" = fmul double %"d_r_neck_z", %"qd_FB_R2"
  %".748" = fsub double 0x8000000000000000, %"d_r_neck_x"
  %"WD_r_neck_z" = fmul double %".748", %"qd_FB_R2"
  %".750" = fadd double %"V_FB_R2_x", %"WD_r_neck_x"
  %".751" = fmul double %"C_FB_R2", %".750"
  %".752" = fadd double %"V_FB_R2_z", %"WD_r_neck_z"
  %".753" = fmul double %"S_FB_R2", %".752"
  %"V_0_24" = fadd double %".751", %".753"
  %".755" = fadd double %"V_FB_R2_z", %"WD_r_neck_z"
  %".756" = fmul double %"C_FB_R2", %".755"
  %".757" = fadd double %"V_FB_R2_x", %"WD_r_neck_x"
  %".758" = fmul double %"S_FB_R2", %".757"
  %"V_2_24" = fsub double %".756", %".758"
  %".760" = getelementptr inbounds double, double* %"params", i64 423
  %"dpt_l_neck_x" = load double, double* %".760"
  %"d_l_neck_x" = fadd double %"d_DWL_x", %"dpt_l_neck_x"
  %".763" = fadd double %"d_DWL_z", %"d_DWYTorso_z"
  %".764" = getelementptr inbounds double, double* %"params", i64 425
  %"dpt_l_neck_z" = load double, double* %".764"
  %"d_l_neck_z" = fadd double %".763", %"dpt_l_neck_z"
  %".767" = fmul double %"C_FB_R2", %"d_l_neck_x"
  %".768" = fadd double %"q_FB_T1", %".767"
  %".769" = fmul double %"S_FB_R2", %"d_l_neck_z"
  %"PT_l_neck_x" = fadd double %".768", %".769"
  %".771" = fmul double %"C_FB_R2", %"d_l_neck_z"
  %".772" = fadd double %"q_FB_T3", %".771"
  %".773" = fmul double %"S_FB_R2", %"d_l_neck_x"
  %"PT_l_neck_z" = fsub double %".772", %".773"
  %"WD_l_neck_x" = fmul double %"d_l_neck_z", %"qd_FB_R2"
  %".776" = fsub double 0x8000000000000000, %"d_l_neck_x"
  %"WD_l_neck_z" = fmul double %".776", %"qd_FB_R2"
  %".778" = fadd double %"V_FB_R2_x", %"WD_l_neck_x"
  %".779" = fmul double %"C_FB_R2", %".778"
  %".780" = fadd double %"V_FB_R2_z", %"WD_l_neck_z"
  %".781" = fmul double %"S_FB_R2", %".780"
  %"V_0_25" = fadd double %".779", %".781"
  %".783" = fadd double %"V_FB_R2_z", %"WD_l_neck_z"
  %".784" = fmul double %"C_FB_R2", %".783"
  %".785" = fadd double %"V_FB_R2_x", %"WD_l_neck_x"
  %".786" = fmul double %"S_FB_R2", %".785"
  %"V_2_25" = fsub double %".784", %".786"
  %".788" = fsub double 0x8000000000000000, %"S_FB_R2"
  %".789" = getelementptr inbounds double, double* %"params", i64 313
  %"d_imu_link_y" = load double, double* %".789"
  %".791" = fsub double 0x8000000000000000, %"S_FB_R2"
  %".792" = getelementptr inbounds double, double* %"params", i64 418
  %"dpt_trunk_com_y" = load double, double* %".792"
  %".794" = fsub double 0x8000000000000000, %"S_FB_R2"
  %".795" = getelementptr inbounds double, double* %"params", i64 421
  %"dpt_r_neck_y" = load double, double* %".795"
  %".797" = fsub double 0x8000000000000000, %"S_FB_R2"
  %".798" = getelementptr inbounds double, double* %"params", i64 424
  %"dpt_l_neck_y" = load double, double* %".798"
  %".800" = fsub double 0x8000000000000000, %"S_FB_R2"
  %".801" = getelementptr inbounds double, double* %"P", i64 0
  store double %"PT_r_heel_x", double* %".801"
  %".803" = getelementptr inbounds double, double* %"P", i64 1
  store double %"P_RKneeSag_y", double* %".803"
  %".805" = getelementptr inbounds double, double* %"P", i64 2
  store double %"PT_r_heel_z", double* %".805"
  %".807" = getelementptr inbounds double, double* %"V", i64 0
  store double %"V_0", double* %".807"
  %".809" = getelementptr inbounds double, double* %"V", i64 1
  store double              0x0, double* %".809"
  %".811" = getelementptr inbounds double, double* %"V", i64 2
  store double %"V_2", double* %".811"
  %".813" = getelementptr inbounds double, double* %"OM", i64 0
  store double              0x0, double* %".813"
  %".815" = getelementptr inbounds double, double* %"OM", i64 1
  store double %"OM_RAnkSag_y", double* %".815"
  %".817" = getelementptr inbounds double, double* %"OM", i64 2
  store double              0x0, double* %".817"
  %".819" = getelementptr inbounds double, double* %"R", i64 0
  store double %"W_RAnkSag_00", double* %".819"
  %".821" = getelementptr inbounds double, double* %"R", i64 1
  store double              0x0, double* %".821"
  %".823" = getelementptr inbounds double, double* %"R", i64 2
  store double %"W_RAnkSag_02", double* %".823"
  %".825" = getelementptr inbounds double, double* %"R", i64 3
  store double              0x0, double* %".825"
  %".827" = getelementptr inbounds double, double* %"R", i64 4
  store double 0x3ff0000000000000, double* %".827"
  %".829" = getelementptr inbounds double, double* %"R", i64 5
  store double              0x0, double* %".829"
  %".831" = getelementptr inbounds double, double* %"R", i64 6
  store double %"W_RAnkSag_20", double* %".831"
  %".833" = getelementptr inbounds double, double* %"R", i64 7
  store double              0x0, double* %".833"
  %".835" = getelementptr inbounds double, double* %"R", i64 8
  store double %"W_RAnkSag_22", double* %".835"
  %".837" = getelementptr inbounds double, double* %"P", i64 3
  store double %"PT_r_ball_x", double* %".837"
  %".839" = getelementptr inbounds double, double* %"P", i64 4
  store double %"P_RKneeSag_y", double* %".839"
  %".841" = getelementptr inbounds double, double* %"P", i64 5
  store double %"PT_r_ball_z", double* %".841"
  %".843" = getelementptr inbounds double, double* %"V", i64 3
  store double %"V_0_2", double* %".843"
  %".845" = getelementptr inbounds double, double* %"V", i64 4
  store double              0x0, double* %".845"
  %".847" = getelementptr inbounds double, double* %"V", i64 5
  store double %"V_2_2", double* %".847"
  %".849" = getelementptr inbounds double, double* %"OM", i64 3
  store double              0x0, double* %".849"
  %".851" = getelementptr inbounds double, double* %"OM", i64 4
  store double %"OM_RAnkSag_y", double* %".851"
  %".853" = getelementptr inbounds double, double* %"OM", i64 5
  store double              0x0, double* %".853"
  %".855" = getelementptr inbounds double, double* %"R", i64 9
  store double %"W_RAnkSag_00", double* %".855"
  %".857" = getelementptr inbounds double, double* %"R", i64 10
  store double              0x0, double* %".857"
  %".859" = getelementptr inbounds double, double* %"R", i64 11
  store double %"W_RAnkSag_02", double* %".859"
  %".861" = getelementptr inbounds double, double* %"R", i64 12
  store double              0x0, double* %".861"
  %".863" = getelementptr inbounds double, double* %"R", i64 13
  store double 0x3ff0000000000000, double* %".863"
  %".865" = getelementptr inbounds double, double* %"R", i64 14
  store double              0x0, double* %".865"
  %".867" = getelementptr inbounds double, double* %"R", i64 15
  store double %"W_RAnkSag_20", double* %".867"
  %".869" = getelementptr inbounds double, double* %"R", i64 16
  store double              0x0, double* %".869"
  %".871" = getelementptr inbounds double, double* %"R", i64 17
  store double %"W_RAnkSag_22", double* %".871"
  %".873" = getelementptr inbounds double, double* %"P", i64 6
  store double %"PT_r_sole_front_left_x", double* %".873"
  %".875" = getelementptr inbounds double, double* %"P", i64 7
  store double %"PT_r_sole_front_left_y", double* %".875"
  %".877" = getelementptr inbounds double, double* %"P", i64 8
  store double %"PT_r_sole_front_left_z", double* %".877"
  %".879" = getelementptr inbounds double, double* %"V", i64 6
  store double %"V_0_3", double* %".879"
  %".881" = getelementptr inbounds double, double* %"V", i64 7
  store double              0x0, double* %".881"
  %".883" = getelementptr inbounds double, double* %"V", i64 8
  store double %"V_2_3", double* %".883"
  %".885" = getelementptr inbounds double, double* %"OM", i64 6
  store double              0x0, double* %".885"
  %".887" = getelementptr inbounds double, double* %"OM", i64 7
  store double %"OM_RAnkSag_y", double* %".887"
  %".889" = getelementptr inbounds double, double* %"OM", i64 8
  store double              0x0, double* %".889"
  %".891" = getelementptr inbounds double, double* %"R", i64 18
  store double %"W_RAnkSag_00", double* %".891"
  %".893" = getelementptr inbounds double, double* %"R", i64 19
  store double              0x0, double* %".893"
  %".895" = getelementptr inbounds double, double* %"R", i64 20
  store double %"W_RAnkSag_02", double* %".895"
  %".897" = getelementptr inbounds double, double* %"R", i64 21
  store double              0x0, double* %".897"
  %".899" = getelementptr inbounds double, double* %"R", i64 22
  store double 0x3ff0000000000000, double* %".899"
  %".901" = getelementptr inbounds double, double* %"R", i64 23
  store double              0x0, double* %".901"
  %".903" = getelementptr inbounds double, double* %"R", i64 24
  store double %"W_RAnkSag_20", double* %".903"
  %".905" = getelementptr inbounds double, double* %"R", i64 25
  store double              0x0, double* %".905"
  %".907" = getelementptr inbounds double, double* %"R", i64 26
  store double %"W_RAnkSag_22", double* %".907"
  %".909" = getelementptr inbounds double, double* %"P", i64 9
  store double %"PT_r_sole_front_right_x", double* %".909"
  %".911" = getelementptr inbounds double, double* %"P", i64 10
  store double %"PT_r_sole_front_right_y", double* %".911"
  %".913" = getelementptr inbounds double, double* %"P", i64 11
  store double %"PT_r_sole_front_right_z", double* %".913"
  %".915" = getelementptr inbounds double, double* %"V", i64 9
  store double %"V_0_4", double* %".915"
  %".917" = getelementptr inbounds double, double* %"V", i64 10
  store double              0x0, double* %".917"
  %".919" = getelementptr inbounds double, double* %"V", i64 11
  store double %"V_2_4", double* %".919"
  %".921" = getelementptr inbounds double, double* %"OM", i64 9
  store double              0x0, double* %".921"
  %".923" = getelementptr inbounds double, double* %"OM", i64 10
  store double %"OM_RAnkSag_y", double* %".923"
  %".925" = getelementptr inbounds double, double* %"OM", i64 11
  store double              0x0, double* %".925"
  %".927" = getelementptr inbounds double, double* %"R", i64 27
  store double %"W_RAnkSag_00", double* %".927"
  %".929" = getelementptr inbounds double, double* %"R", i64 28
  store double              0x0, double* %".929"
  %".931" = getelementptr inbounds double, double* %"R", i64 29
  store double %"W_RAnkSag_02", double* %".931"
  %".933" = getelementptr inbounds double, double* %"R", i64 30
  store double              0x0, double* %".933"
  %".935" = getelementptr inbounds double, double* %"R", i64 31
  store double 0x3ff0000000000000, double* %".935"
  %".937" = getelementptr inbounds double, double* %"R", i64 32
  store double              0x0, double* %".937"
  %".939" = getelementptr inbounds double, double* %"R", i64 33
  store double %"W_RAnkSag_20", double* %".939"
  %".941" = getelementptr inbounds double, double* %"R", i64 34
  store double              0x0, double* %".941"
  %".943" = getelementptr inbounds double, double* %"R", i64 35
  store double %"W_RAnkSag_22", double* %".943"
  %".945" = getelementptr inbounds double, double* %"P", i64 12
  store double %"PT_r_sole_back_left_x", double* %".945"
  %".947" = getelementptr inbounds double, double* %"P", i64 13
  store double %"PT_r_sole_back_left_y", double* %".947"
  %".949" = getelementptr inbounds double, double* %"P", i64 14
  store double %"PT_r_sole_back_left_z", double* %".949"
  %".951" = getelementptr inbounds double, double* %"V", i64 12
  store double %"V_0_5", double* %".951"
  %".953" = getelementptr inbounds double, double* %"V", i64 13
  store double              0x0, double* %".953"
  %".955" = getelementptr inbounds double, double* %"V", i64 14
  store double %"V_2_5", double* %".955"
  %".957" = getelementptr inbounds double, double* %"OM", i64 12
  store double              0x0, double* %".957"
  %".959" = getelementptr inbounds double, double* %"OM", i64 13
  store double %"OM_RAnkSag_y", double* %".959"
  %".961" = getelementptr inbounds double, double* %"OM", i64 14
  store double              0x0, double* %".961"
  %".963" = getelementptr inbounds double, double* %"R", i64 36
  store double %"W_RAnkSag_00", double* %".963"
  %".965" = getelementptr inbounds double, double* %"R", i64 37
  store double              0x0, double* %".965"
  %".967" = getelementptr inbounds double, double* %"R", i64 38
  store double %"W_RAnkSag_02", double* %".967"
  %".969" = getelementptr inbounds double, double* %"R", i64 39
  store double              0x0, double* %".969"
  %".971" = getelementptr inbounds double, double* %"R", i64 40
  store double 0x3ff0000000000000, double* %".971"
  %".973" = getelementptr inbounds double, double* %"R", i64 41
  store double              0x0, double* %".973"
  %".975" = getelementptr inbounds double, double* %"R", i64 42
  store double %"W_RAnkSag_20", double* %".975"
  %".977" = getelementptr inbounds double, double* %"R", i64 43
  store double              0x0, double* %".977"
  %".979" = getelementptr inbounds double, double* %"R", i64 44
  store double %"W_RAnkSag_22", double* %".979"
  %".981" = getelementptr inbounds double, double* %"P", i64 15
  store double %"PT_r_sole_back_right_x", double* %".981"
  %".983" = getelementptr inbounds double, double* %"P", i64 16
  store double %"PT_r_sole_back_right_y", double* %".983"
  %".985" = getelementptr inbounds double, double* %"P", i64 17
  store double %"PT_r_sole_back_right_z", double* %".985"
  %".987" = getelementptr inbounds double, double* %"V", i64 15
  store double %"V_0_6", double* %".987"
  %".989" = getelementptr inbounds double, double* %"V", i64 16
  store double              0x0, double* %".989"
  %".991" = getelementptr inbounds double, double* %"V", i64 17
  store double %"V_2_6", double* %".991"
  %".993" = getelementptr inbounds double, double* %"OM", i64 15
  store double              0x0, double* %".993"
  %".995" = getelementptr inbounds double, double* %"OM", i64 16
  store double %"OM_RAnkSag_y", double* %".995"
  %".997" = getelementptr inbounds double, double* %"OM", i64 17
  store double              0x0, double* %".997"
  %".999" = getelementptr inbounds double, double* %"R", i64 45
  store double %"W_RAnkSag_00", double* %".999"
  %".1001" = getelementptr inbounds double, double* %"R", i64 46
  store double              0x0, double* %".1001"
  %".1003" = getelementptr inbounds double, double* %"R", i64 47
  store double %"W_RAnkSag_02", double* %".1003"
  %".1005" = getelementptr inbounds double, double* %"R", i64 48
  store double              0x0, double* %".1005"
  %".1007" = getelementptr inbounds double, double* %"R", i64 49
  store double 0x3ff0000000000000, double* %".1007"
  %".1009" = getelementptr inbounds double, double* %"R", i64 50
  store double              0x0, double* %".1009"
  %".1011" = getelementptr inbounds double, double* %"R", i64 51
  store double %"W_RAnkSag_20", double* %".1011"
  %".1013" = getelementptr inbounds double, double* %"R", i64 52
  store double              0x0, double* %".1013"
  %".1015" = getelementptr inbounds double, double* %"R", i64 53
  store double %"W_RAnkSag_22", double* %".1015"
  %".1017" = getelementptr inbounds double, double* %"P", i64 18
  store double %"PT_r_sole_x", double* %".1017"
  %".1019" = getelementptr inbounds double, double* %"P", i64 19
  store double %"P_RKneeSag_y", double* %".1019"
  %".1021" = getelementptr inbounds double, double* %"P", i64 20
  store double %"PT_r_sole_z", double* %".1021"
  %".1023" = getelementptr inbounds double, double* %"V", i64 18
  store double %"V_0_7", double* %".1023"
  %".1025" = getelementptr inbounds double, double* %"V", i64 19
  store double              0x0, double* %".1025"
  %".1027" = getelementptr inbounds double, double* %"V", i64 20
  store double %"V_2_7", double* %".1027"
  %".1029" = getelementptr inbounds double, double* %"OM", i64 18
  store double              0x0, double* %".1029"
  %".1031" = getelementptr inbounds double, double* %"OM", i64 19
  store double %"OM_RAnkSag_y", double* %".1031"
  %".1033" = getelementptr inbounds double, double* %"OM", i64 20
  store double              0x0, double* %".1033"
  %".1035" = getelementptr inbounds double, double* %"R", i64 54
  store double %"W_RAnkSag_00", double* %".1035"
  %".1037" = getelementptr inbounds double, double* %"R", i64 55
  store double              0x0, double* %".1037"
  %".1039" = getelementptr inbounds double, double* %"R", i64 56
  store double %"W_RAnkSag_02", double* %".1039"
  %".1041" = getelementptr inbounds double, double* %"R", i64 57
  store double              0x0, double* %".1041"
  %".1043" = getelementptr inbounds double, double* %"R", i64 58
  store double 0x3ff0000000000000, double* %".1043"
  %".1045" = getelementptr inbounds double, double* %"R", i64 59
  store double              0x0, double* %".1045"
  %".1047" = getelementptr inbounds double, double* %"R", i64 60
  store double %"W_RAnkSag_20", double* %".1047"
  %".1049" = getelementptr inbounds double, double* %"R", i64 61
  store double              0x0, double* %".1049"
  %".1051" = getelementptr inbounds double, double* %"R", i64 62
  store double %"W_RAnkSag_22", double* %".1051"
  %".1053" = getelementptr inbounds double, double* %"P", i64 21
  store double %"PT_r_leg_ft_x", double* %".1053"
  %".1055" = getelementptr inbounds double, double* %"P", i64 22
  store double %"P_RKneeSag_y", double* %".1055"
  %".1057" = getelementptr inbounds double, double* %"P", i64 23
  store double %"PT_r_leg_ft_z", double* %".1057"
  %".1059" = getelementptr inbounds double, double* %"V", i64 21
  store double %"V_0_8", double* %".1059"
  %".1061" = getelementptr inbounds double, double* %"V", i64 22
  store double              0x0, double* %".1061"
  %".1063" = getelementptr inbounds double, double* %"V", i64 23
  store double %"V_2_8", double* %".1063"
  %".1065" = getelementptr inbounds double, double* %"OM", i64 21
  store double              0x0, double* %".1065"
  %".1067" = getelementptr inbounds double, double* %"OM", i64 22
  store double %"OM_RAnkSag_y", double* %".1067"
  %".1069" = getelementptr inbounds double, double* %"OM", i64 23
  store double              0x0, double* %".1069"
  %".1071" = getelementptr inbounds double, double* %"R", i64 63
  store double %"W_RAnkSag_00", double* %".1071"
  %".1073" = getelementptr inbounds double, double* %"R", i64 64
  store double              0x0, double* %".1073"
  %".1075" = getelementptr inbounds double, double* %"R", i64 65
  store double %"W_RAnkSag_02", double* %".1075"
  %".1077" = getelementptr inbounds double, double* %"R", i64 66
  store double              0x0, double* %".1077"
  %".1079" = getelementptr inbounds double, double* %"R", i64 67
  store double 0x3ff0000000000000, double* %".1079"
  %".1081" = getelementptr inbounds double, double* %"R", i64 68
  store double              0x0, double* %".1081"
  %".1083" = getelementptr inbounds double, double* %"R", i64 69
  store double %"W_RAnkSag_20", double* %".1083"
  %".1085" = getelementptr inbounds double, double* %"R", i64 70
  store double              0x0, double* %".1085"
  %".1087" = getelementptr inbounds double, double* %"R", i64 71
  store double %"W_RAnkSag_22", double* %".1087"
  %".1089" = getelementptr inbounds double, double* %"P", i64 24
  store double %"P_RAnkSag_x", double* %".1089"
  %".1091" = getelementptr inbounds double, double* %"P", i64 25
  store double %"P_RKneeSag_y", double* %".1091"
  %".1093" = getelementptr inbounds double, double* %"P", i64 26
  store double %"P_RAnkSag_z", double* %".1093"
  %".1095" = getelementptr inbounds double, double* %"V", i64 24
  store double %"V_0_9", double* %".1095"
  %".1097" = getelementptr inbounds double, double* %"V", i64 25
  store double              0x0, double* %".1097"
  %".1099" = getelementptr inbounds double, double* %"V", i64 26
  store double %"V_2_9", double* %".1099"
  %".1101" = getelementptr inbounds double, double* %"OM", i64 24
  store double              0x0, double* %".1101"
  %".1103" = getelementptr inbounds double, double* %"OM", i64 25
  store double %"OM_RAnkSag_y", double* %".1103"
  %".1105" = getelementptr inbounds double, double* %"OM", i64 26
  store double              0x0, double* %".1105"
  %".1107" = getelementptr inbounds double, double* %"R", i64 72
  store double %"W_RAnkSag_00", double* %".1107"
  %".1109" = getelementptr inbounds double, double* %"R", i64 73
  store double              0x0, double* %".1109"
  %".1111" = getelementptr inbounds double, double* %"R", i64 74
  store double %"W_RAnkSag_02", double* %".1111"
  %".1113" = getelementptr inbounds double, double* %"R", i64 75
  store double              0x0, double* %".1113"
  %".1115" = getelementptr inbounds double, double* %"R", i64 76
  store double 0x3ff0000000000000, double* %".1115"
  %".1117" = getelementptr inbounds double, double* %"R", i64 77
  store double              0x0, double* %".1117"
  %".1119" = getelementptr inbounds double, double* %"R", i64 78
  store double %"W_RAnkSag_20", double* %".1119"
  %".1121" = getelementptr inbounds double, double* %"R", i64 79
  store double              0x0, double* %".1121"
  %".1123" = getelementptr inbounds double, double* %"R", i64 80
  store double %"W_RAnkSag_22", double* %".1123"
  %".1125" = getelementptr inbounds double, double* %"P", i64 27
  store double %"PT_l_heel_x", double* %".1125"
  %".1127" = getelementptr inbounds double, double* %"P", i64 28
  store double %"P_LKneeSag_y", double* %".1127"
  %".1129" = getelementptr inbounds double, double* %"P", i64 29
  store double %"PT_l_heel_z", double* %".1129"
  %".1131" = getelementptr inbounds double, double* %"V", i64 27
  store double %"V_0_10", double* %".1131"
  %".1133" = getelementptr inbounds double, double* %"V", i64 28
  store double              0x0, double* %".1133"
  %".1135" = getelementptr inbounds double, double* %"V", i64 29
  store double %"V_2_10", double* %".1135"
  %".1137" = getelementptr inbounds double, double* %"OM", i64 27
  store double              0x0, double* %".1137"
  %".1139" = getelementptr inbounds double, double* %"OM", i64 28
  store double %"OM_LAnkSag_y", double* %".1139"
  %".1141" = getelementptr inbounds double, double* %"OM", i64 29
  store double              0x0, double* %".1141"
  %".1143" = getelementptr inbounds double, double* %"R", i64 81
  store double %"W_LAnkSag_00", double* %".1143"
  %".1145" = getelementptr inbounds double, double* %"R", i64 82
  store double              0x0, double* %".1145"
  %".1147" = getelementptr inbounds double, double* %"R", i64 83
  store double %"W_LAnkSag_02", double* %".1147"
  %".1149" = getelementptr inbounds double, double* %"R", i64 84
  store double              0x0, double* %".1149"
  %".1151" = getelementptr inbounds double, double* %"R", i64 85
  store double 0x3ff0000000000000, double* %".1151"
  %".1153" = getelementptr inbounds double, double* %"R", i64 86
  store double              0x0, double* %".1153"
  %".1155" = getelementptr inbounds double, double* %"R", i64 87
  store double %"W_LAnkSag_20", double* %".1155"
  %".1157" = getelementptr inbounds double, double* %"R", i64 88
  store double              0x0, double* %".1157"
  %".1159" = getelementptr inbounds double, double* %"R", i64 89
  store double %"W_LAnkSag_22", double* %".1159"
  %".1161" = getelementptr inbounds double, double* %"P", i64 30
  store double %"PT_l_ball_x", double* %".1161"
  %".1163" = getelementptr inbounds double, double* %"P", i64 31
  store double %"P_LKneeSag_y", double* %".1163"
  %".1165" = getelementptr inbounds double, double* %"P", i64 32
  store double %"PT_l_ball_z", double* %".1165"
  %".1167" = getelementptr inbounds double, double* %"V", i64 30
  store double %"V_0_11", double* %".1167"
  %".1169" = getelementptr inbounds double, double* %"V", i64 31
  store double              0x0, double* %".1169"
  %".1171" = getelementptr inbounds double, double* %"V", i64 32
  store double %"V_2_11", double* %".1171"
  %".1173" = getelementptr inbounds double, double* %"OM", i64 30
  store double              0x0, double* %".1173"
  %".1175" = getelementptr inbounds double, double* %"OM", i64 31
  store double %"OM_LAnkSag_y", double* %".1175"
  %".1177" = getelementptr inbounds double, double* %"OM", i64 32
  store double              0x0, double* %".1177"
  %".1179" = getelementptr inbounds double, double* %"R", i64 90
  store double %"W_LAnkSag_00", double* %".1179"
  %".1181" = getelementptr inbounds double, double* %"R", i64 91
  store double              0x0, double* %".1181"
  %".1183" = getelementptr inbounds double, double* %"R", i64 92
  store double %"W_LAnkSag_02", double* %".1183"
  %".1185" = getelementptr inbounds double, double* %"R", i64 93
  store double              0x0, double* %".1185"
  %".1187" = getelementptr inbounds double, double* %"R", i64 94
  store double 0x3ff0000000000000, double* %".1187"
  %".1189" = getelementptr inbounds double, double* %"R", i64 95
  store double              0x0, double* %".1189"
  %".1191" = getelementptr inbounds double, double* %"R", i64 96
  store double %"W_LAnkSag_20", double* %".1191"
  %".1193" = getelementptr inbounds double, double* %"R", i64 97
  store double              0x0, double* %".1193"
  %".1195" = getelementptr inbounds double, double* %"R", i64 98
  store double %"W_LAnkSag_22", double* %".1195"
  %".1197" = getelementptr inbounds double, double* %"P", i64 33
  store double %"PT_l_sole_front_left_x", double* %".1197"
  %".1199" = getelementptr inbounds double, double* %"P", i64 34
  store double %"PT_l_sole_front_left_y", double* %".1199"
  %".1201" = getelementptr inbounds double, double* %"P", i64 35
  store double %"PT_l_sole_front_left_z", double* %".1201"
  %".1203" = getelementptr inbounds double, double* %"V", i64 33
  store double %"V_0_12", double* %".1203"
  %".1205" = getelementptr inbounds double, double* %"V", i64 34
  store double              0x0, double* %".1205"
  %".1207" = getelementptr inbounds double, double* %"V", i64 35
  store double %"V_2_12", double* %".1207"
  %".1209" = getelementptr inbounds double, double* %"OM", i64 33
  store double              0x0, double* %".1209"
  %".1211" = getelementptr inbounds double, double* %"OM", i64 34
  store double %"OM_LAnkSag_y", double* %".1211"
  %".1213" = getelementptr inbounds double, double* %"OM", i64 35
  store double              0x0, double* %".1213"
  %".1215" = getelementptr inbounds double, double* %"R", i64 99
  store double %"W_LAnkSag_00", double* %".1215"
  %".1217" = getelementptr inbounds double, double* %"R", i64 100
  store double              0x0, double* %".1217"
  %".1219" = getelementptr inbounds double, double* %"R", i64 101
  store double %"W_LAnkSag_02", double* %".1219"
  %".1221" = getelementptr inbounds double, double* %"R", i64 102
  store double              0x0, double* %".1221"
  %".1223" = getelementptr inbounds double, double* %"R", i64 103
  store double 0x3ff0000000000000, double* %".1223"
  %".1225" = getelementptr inbounds double, double* %"R", i64 104
  store double              0x0, double* %".1225"
  %".1227" = getelementptr inbounds double, double* %"R", i64 105
  store double %"W_LAnkSag_20", double* %".1227"
  %".1229" = getelementptr inbounds double, double* %"R", i64 106
  store double              0x0, double* %".1229"
  %".1231" = getelementptr inbounds double, double* %"R", i64 107
  store double %"W_LAnkSag_22", double* %".1231"
  %".1233" = getelementptr inbounds double, double* %"P", i64 36
  store double %"PT_l_sole_front_right_x", double* %".1233"
  %".1235" = getelementptr inbounds double, double* %"P", i64 37
  store double %"PT_l_sole_front_right_y", double* %".1235"
  %".1237" = getelementptr inbounds double, double* %"P", i64 38
  store double %"PT_l_sole_front_right_z", double* %".1237"
  %".1239" = getelementptr inbounds double, double* %"V", i64 36
  store double %"V_0_13", double* %".1239"
  %".1241" = getelementptr inbounds double, double* %"V", i64 37
  store double              0x0, double* %".1241"
  %".1243" = getelementptr inbounds double, double* %"V", i64 38
  store double %"V_2_13", double* %".1243"
  %".1245" = getelementptr inbounds double, double* %"OM", i64 36
  store double              0x0, double* %".1245"
  %".1247" = getelementptr inbounds double, double* %"OM", i64 37
  store double %"OM_LAnkSag_y", double* %".1247"
  %".1249" = getelementptr inbounds double, double* %"OM", i64 38
  store double              0x0, double* %".1249"
  %".1251" = getelementptr inbounds double, double* %"R", i64 108
  store double %"W_LAnkSag_00", double* %".1251"
  %".1253" = getelementptr inbounds double, double* %"R", i64 109
  store double              0x0, double* %".1253"
  %".1255" = getelementptr inbounds double, double* %"R", i64 110
  store double %"W_LAnkSag_02", double* %".1255"
  %".1257" = getelementptr inbounds double, double* %"R", i64 111
  store double              0x0, double* %".1257"
  %".1259" = getelementptr inbounds double, double* %"R", i64 112
  store double 0x3ff0000000000000, double* %".1259"
  %".1261" = getelementptr inbounds double, double* %"R", i64 113
  store double              0x0, double* %".1261"
  %".1263" = getelementptr inbounds double, double* %"R", i64 114
  store double %"W_LAnkSag_20", double* %".1263"
  %".1265" = getelementptr inbounds double, double* %"R", i64 115
  store double              0x0, double* %".1265"
  %".1267" = getelementptr inbounds double, double* %"R", i64 116
  store double %"W_LAnkSag_22", double* %".1267"
  %".1269" = getelementptr inbounds double, double* %"P", i64 39
  store double %"PT_l_sole_back_left_x", double* %".1269"
  %".1271" = getelementptr inbounds double, double* %"P", i64 40
  store double %"PT_l_sole_back_left_y", double* %".1271"
  %".1273" = getelementptr inbounds double, double* %"P", i64 41
  store double %"PT_l_sole_back_left_z", double* %".1273"
  %".1275" = getelementptr inbounds double, double* %"V", i64 39
  store double %"V_0_14", double* %".1275"
  %".1277" = getelementptr inbounds double, double* %"V", i64 40
  store double              0x0, double* %".1277"
  %".1279" = getelementptr inbounds double, double* %"V", i64 41
  store double %"V_2_14", double* %".1279"
  %".1281" = getelementptr inbounds double, double* %"OM", i64 39
  store double              0x0, double* %".1281"
  %".1283" = getelementptr inbounds double, double* %"OM", i64 40
  store double %"OM_LAnkSag_y", double* %".1283"
  %".1285" = getelementptr inbounds double, double* %"OM", i64 41
  store double              0x0, double* %".1285"
  %".1287" = getelementptr inbounds double, double* %"R", i64 117
  store double %"W_LAnkSag_00", double* %".1287"
  %".1289" = getelementptr inbounds double, double* %"R", i64 118
  store double              0x0, double* %".1289"
  %".1291" = getelementptr inbounds double, double* %"R", i64 119
  store double %"W_LAnkSag_02", double* %".1291"
  %".1293" = getelementptr inbounds double, double* %"R", i64 120
  store double              0x0, double* %".1293"
  %".1295" = getelementptr inbounds double, double* %"R", i64 121
  store double 0x3ff0000000000000, double* %".1295"
  %".1297" = getelementptr inbounds double, double* %"R", i64 122
  store double              0x0, double* %".1297"
  %".1299" = getelementptr inbounds double, double* %"R", i64 123
  store double %"W_LAnkSag_20", double* %".1299"
  %".1301" = getelementptr inbounds double, double* %"R", i64 124
  store double              0x0, double* %".1301"
  %".1303" = getelementptr inbounds double, double* %"R", i64 125
  store double %"W_LAnkSag_22", double* %".1303"
  %".1305" = getelementptr inbounds double, double* %"P", i64 42
  store double %"PT_l_sole_back_right_x", double* %".1305"
  %".1307" = getelementptr inbounds double, double* %"P", i64 43
  store double %"PT_l_sole_back_right_y", double* %".1307"
  %".1309" = getelementptr inbounds double, double* %"P", i64 44
  store double %"PT_l_sole_back_right_z", double* %".1309"
  %".1311" = getelementptr inbounds double, double* %"V", i64 42
  store double %"V_0_15", double* %".1311"
  %".1313" = getelementptr inbounds double, double* %"V", i64 43
  store double              0x0, double* %".1313"
  %".1315" = getelementptr inbounds double, double* %"V", i64 44
  store double %"V_2_15", double* %".1315"
  %".1317" = getelementptr inbounds double, double* %"OM", i64 42
  store double              0x0, double* %".1317"
  %".1319" = getelementptr inbounds double, double* %"OM", i64 43
  store double %"OM_LAnkSag_y", double* %".1319"
  %".1321" = getelementptr inbounds double, double* %"OM", i64 44
  store double              0x0, double* %".1321"
  %".1323" = getelementptr inbounds double, double* %"R", i64 126
  store double %"W_LAnkSag_00", double* %".1323"
  %".1325" = getelementptr inbounds double, double* %"R", i64 127
  store double              0x0, double* %".1325"
  %".1327" = getelementptr inbounds double, double* %"R", i64 128
  store double %"W_LAnkSag_02", double* %".1327"
  %".1329" = getelementptr inbounds double, double* %"R", i64 129
  store double              0x0, double* %".1329"
  %".1331" = getelementptr inbounds double, double* %"R", i64 130
  store double 0x3ff0000000000000, double* %".1331"
  %".1333" = getelementptr inbounds double, double* %"R", i64 131
  store double              0x0, double* %".1333"
  %".1335" = getelementptr inbounds double, double* %"R", i64 132
  store double %"W_LAnkSag_20", double* %".1335"
  %".1337" = getelementptr inbounds double, double* %"R", i64 133
  store double              0x0, double* %".1337"
  %".1339" = getelementptr inbounds double, double* %"R", i64 134
  store double %"W_LAnkSag_22", double* %".1339"
  %".1341" = getelementptr inbounds double, double* %"P", i64 45
  store double %"PT_l_sole_x", double* %".1341"
  %".1343" = getelementptr inbounds double, double* %"P", i64 46
  store double %"P_LKneeSag_y", double* %".1343"
  %".1345" = getelementptr inbounds double, double* %"P", i64 47
  store double %"PT_l_sole_z", double* %".1345"
  %".1347" = getelementptr inbounds double, double* %"V", i64 45
  store double %"V_0_16", double* %".1347"
  %".1349" = getelementptr inbounds double, double* %"V", i64 46
  store double              0x0, double* %".1349"
  %".1351" = getelementptr inbounds double, double* %"V", i64 47
  store double %"V_2_16", double* %".1351"
  %".1353" = getelementptr inbounds double, double* %"OM", i64 45
  store double              0x0, double* %".1353"
  %".1355" = getelementptr inbounds double, double* %"OM", i64 46
  store double %"OM_LAnkSag_y", double* %".1355"
  %".1357" = getelementptr inbounds double, double* %"OM", i64 47
  store double              0x0, double* %".1357"
  %".1359" = getelementptr inbounds double, double* %"R", i64 135
  store double %"W_LAnkSag_00", double* %".1359"
  %".1361" = getelementptr inbounds double, double* %"R", i64 136
  store double              0x0, double* %".1361"
  %".1363" = getelementptr inbounds double, double* %"R", i64 137
  store double %"W_LAnkSag_02", double* %".1363"
  %".1365" = getelementptr inbounds double, double* %"R", i64 138
  store double              0x0, double* %".1365"
  %".1367" = getelementptr inbounds double, double* %"R", i64 139
  store double 0x3ff0000000000000, double* %".1367"
  %".1369" = getelementptr inbounds double, double* %"R", i64 140
  store double              0x0, double* %".1369"
  %".1371" = getelementptr inbounds double, double* %"R", i64 141
  store double %"W_LAnkSag_20", double* %".1371"
  %".1373" = getelementptr inbounds double, double* %"R", i64 142
  store double              0x0, double* %".1373"
  %".1375" = getelementptr inbounds double, double* %"R", i64 143
  store double %"W_LAnkSag_22", double* %".1375"
  %".1377" = getelementptr inbounds double, double* %"P", i64 48
  store double %"PT_l_leg_ft_x", double* %".1377"
  %".1379" = getelementptr inbounds double, double* %"P", i64 49
  store double %"P_LKneeSag_y", double* %".1379"
  %".1381" = getelementptr inbounds double, double* %"P", i64 50
  store double %"PT_l_leg_ft_z", double* %".1381"
  %".1383" = getelementptr inbounds double, double* %"V", i64 48
  store double %"V_0_17", double* %".1383"
  %".1385" = getelementptr inbounds double, double* %"V", i64 49
  store double              0x0, double* %".1385"
  %".1387" = getelementptr inbounds double, double* %"V", i64 50
  store double %"V_2_17", double* %".1387"
  %".1389" = getelementptr inbounds double, double* %"OM", i64 48
  store double              0x0, double* %".1389"
  %".1391" = getelementptr inbounds double, double* %"OM", i64 49
  store double %"OM_LAnkSag_y", double* %".1391"
  %".1393" = getelementptr inbounds double, double* %"OM", i64 50
  store double              0x0, double* %".1393"
  %".1395" = getelementptr inbounds double, double* %"R", i64 144
  store double %"W_LAnkSag_00", double* %".1395"
  %".1397" = getelementptr inbounds double, double* %"R", i64 145
  store double              0x0, double* %".1397"
  %".1399" = getelementptr inbounds double, double* %"R", i64 146
  store double %"W_LAnkSag_02", double* %".1399"
  %".1401" = getelementptr inbounds double, double* %"R", i64 147
  store double              0x0, double* %".1401"
  %".1403" = getelementptr inbounds double, double* %"R", i64 148
  store double 0x3ff0000000000000, double* %".1403"
  %".1405" = getelementptr inbounds double, double* %"R", i64 149
  store double              0x0, double* %".1405"
  %".1407" = getelementptr inbounds double, double* %"R", i64 150
  store double %"W_LAnkSag_20", double* %".1407"
  %".1409" = getelementptr inbounds double, double* %"R", i64 151
  store double              0x0, double* %".1409"
  %".1411" = getelementptr inbounds double, double* %"R", i64 152
  store double %"W_LAnkSag_22", double* %".1411"
  %".1413" = getelementptr inbounds double, double* %"P", i64 51
  store double %"P_LAnkSag_x", double* %".1413"
  %".1415" = getelementptr inbounds double, double* %"P", i64 52
  store double %"P_LKneeSag_y", double* %".1415"
  %".1417" = getelementptr inbounds double, double* %"P", i64 53
  store double %"P_LAnkSag_z", double* %".1417"
  %".1419" = getelementptr inbounds double, double* %"V", i64 51
  store double %"V_0_18", double* %".1419"
  %".1421" = getelementptr inbounds double, double* %"V", i64 52
  store double              0x0, double* %".1421"
  %".1423" = getelementptr inbounds double, double* %"V", i64 53
  store double %"V_2_18", double* %".1423"
  %".1425" = getelementptr inbounds double, double* %"OM", i64 51
  store double              0x0, double* %".1425"
  %".1427" = getelementptr inbounds double, double* %"OM", i64 52
  store double %"OM_LAnkSag_y", double* %".1427"
  %".1429" = getelementptr inbounds double, double* %"OM", i64 53
  store double              0x0, double* %".1429"
  %".1431" = getelementptr inbounds double, double* %"R", i64 153
  store double %"W_LAnkSag_00", double* %".1431"
  %".1433" = getelementptr inbounds double, double* %"R", i64 154
  store double              0x0, double* %".1433"
  %".1435" = getelementptr inbounds double, double* %"R", i64 155
  store double %"W_LAnkSag_02", double* %".1435"
  %".1437" = getelementptr inbounds double, double* %"R", i64 156
  store double              0x0, double* %".1437"
  %".1439" = getelementptr inbounds double, double* %"R", i64 157
  store double 0x3ff0000000000000, double* %".1439"
  %".1441" = getelementptr inbounds double, double* %"R", i64 158
  store double              0x0, double* %".1441"
  %".1443" = getelementptr inbounds double, double* %"R", i64 159
  store double %"W_LAnkSag_20", double* %".1443"
  %".1445" = getelementptr inbounds double, double* %"R", i64 160
  store double              0x0, double* %".1445"
  %".1447" = getelementptr inbounds double, double* %"R", i64 161
  store double %"W_LAnkSag_22", double* %".1447"
  %".1449" = getelementptr inbounds double, double* %"P", i64 54
  store double %"q_FB_T1", double* %".1449"
  %".1451" = getelementptr inbounds double, double* %"P", i64 55
  store double %"PT_r_hip_y", double* %".1451"
  %".1453" = getelementptr inbounds double, double* %"P", i64 56
  store double %"q_FB_T3", double* %".1453"
  %".1455" = getelementptr inbounds double, double* %"V", i64 54
  store double %"V_0_19", double* %".1455"
  %".1457" = getelementptr inbounds double, double* %"V", i64 55
  store double              0x0, double* %".1457"
  %".1459" = getelementptr inbounds double, double* %"V", i64 56
  store double %"V_2_19", double* %".1459"
  %".1461" = getelementptr inbounds double, double* %"OM", i64 54
  store double              0x0, double* %".1461"
  %".1463" = getelementptr inbounds double, double* %"OM", i64 55
  store double %"OM_RHipSag_y", double* %".1463"
  %".1465" = getelementptr inbounds double, double* %"OM", i64 56
  store double              0x0, double* %".1465"
  %".1467" = getelementptr inbounds double, double* %"R", i64 162
  store double %"W_RHipSag_00", double* %".1467"
  %".1469" = getelementptr inbounds double, double* %"R", i64 163
  store double              0x0, double* %".1469"
  %".1471" = getelementptr inbounds double, double* %"R", i64 164
  store double %"W_RHipSag_02", double* %".1471"
  %".1473" = getelementptr inbounds double, double* %"R", i64 165
  store double              0x0, double* %".1473"
  %".1475" = getelementptr inbounds double, double* %"R", i64 166
  store double 0x3ff0000000000000, double* %".1475"
  %".1477" = getelementptr inbounds double, double* %"R", i64 167
  store double              0x0, double* %".1477"
  %".1479" = getelementptr inbounds double, double* %"R", i64 168
  store double %"W_RHipSag_20", double* %".1479"
  %".1481" = getelementptr inbounds double, double* %"R", i64 169
  store double              0x0, double* %".1481"
  %".1483" = getelementptr inbounds double, double* %"R", i64 170
  store double %"W_RHipSag_22", double* %".1483"
  %".1485" = getelementptr inbounds double, double* %"P", i64 57
  store double %"q_FB_T1", double* %".1485"
  %".1487" = getelementptr inbounds double, double* %"P", i64 58
  store double %"PT_l_hip_y", double* %".1487"
  %".1489" = getelementptr inbounds double, double* %"P", i64 59
  store double %"q_FB_T3", double* %".1489"
  %".1491" = getelementptr inbounds double, double* %"V", i64 57
  store double %"V_0_20", double* %".1491"
  %".1493" = getelementptr inbounds double, double* %"V", i64 58
  store double              0x0, double* %".1493"
  %".1495" = getelementptr inbounds double, double* %"V", i64 59
  store double %"V_2_20", double* %".1495"
  %".1497" = getelementptr inbounds double, double* %"OM", i64 57
  store double              0x0, double* %".1497"
  %".1499" = getelementptr inbounds double, double* %"OM", i64 58
  store double %"OM_LHipSag_y", double* %".1499"
  %".1501" = getelementptr inbounds double, double* %"OM", i64 59
  store double              0x0, double* %".1501"
  %".1503" = getelementptr inbounds double, double* %"R", i64 171
  store double %"W_LHipSag_00", double* %".1503"
  %".1505" = getelementptr inbounds double, double* %"R", i64 172
  store double              0x0, double* %".1505"
  %".1507" = getelementptr inbounds double, double* %"R", i64 173
  store double %"W_LHipSag_02", double* %".1507"
  %".1509" = getelementptr inbounds double, double* %"R", i64 174
  store double              0x0, double* %".1509"
  %".1511" = getelementptr inbounds double, double* %"R", i64 175
  store double 0x3ff0000000000000, double* %".1511"
  %".1513" = getelementptr inbounds double, double* %"R", i64 176
  store double              0x0, double* %".1513"
  %".1515" = getelementptr inbounds double, double* %"R", i64 177
  store double %"W_LHipSag_20", double* %".1515"
  %".1517" = getelementptr inbounds double, double* %"R", i64 178
  store double              0x0, double* %".1517"
  %".1519" = getelementptr inbounds double, double* %"R", i64 179
  store double %"W_LHipSag_22", double* %".1519"
  %".1521" = getelementptr inbounds double, double* %"P", i64 60
  store double %"q_FB_T1", double* %".1521"
  %".1523" = getelementptr inbounds double, double* %"P", i64 61
  store double              0x0, double* %".1523"
  %".1525" = getelementptr inbounds double, double* %"P", i64 62
  store double %"q_FB_T3", double* %".1525"
  %".1527" = getelementptr inbounds double, double* %"V", i64 60
  store double %"V_0_21", double* %".1527"
  %".1529" = getelementptr inbounds double, double* %"V", i64 61
  store double              0x0, double* %".1529"
  %".1531" = getelementptr inbounds double, double* %"V", i64 62
  store double %"V_2_21", double* %".1531"
  %".1533" = getelementptr inbounds double, double* %"OM", i64 60
  store double              0x0, double* %".1533"
  %".1535" = getelementptr inbounds double, double* %"OM", i64 61
  store double %"qd_FB_R2", double* %".1535"
  %".1537" = getelementptr inbounds double, double* %"OM", i64 62
  store double              0x0, double* %".1537"
  %".1539" = getelementptr inbounds double, double* %"R", i64 180
  store double %"C_FB_R2", double* %".1539"
  %".1541" = getelementptr inbounds double, double* %"R", i64 181
  store double              0x0, double* %".1541"
  %".1543" = getelementptr inbounds double, double* %"R", i64 182
  store double %"S_FB_R2", double* %".1543"
  %".1545" = getelementptr inbounds double, double* %"R", i64 183
  store double              0x0, double* %".1545"
  %".1547" = getelementptr inbounds double, double* %"R", i64 184
  store double 0x3ff0000000000000, double* %".1547"
  %".1549" = getelementptr inbounds double, double* %"R", i64 185
  store double              0x0, double* %".1549"
  %".1551" = getelementptr inbounds double, double* %"R", i64 186
  store double %".788", double* %".1551"
  %".1553" = getelementptr inbounds double, double* %"R", i64 187
  store double              0x0, double* %".1553"
  %".1555" = getelementptr inbounds double, double* %"R", i64 188
  store double %"C_FB_R2", double* %".1555"
  %".1557" = getelementptr inbounds double, double* %"P", i64 63
  store double %"PT_imu_x", double* %".1557"
  %".1559" = getelementptr inbounds double, double* %"P", i64 64
  store double %"d_imu_link_y", double* %".1559"
  %".1561" = getelementptr inbounds double, double* %"P", i64 65
  store double %"PT_imu_z", double* %".1561"
  %".1563" = getelementptr inbounds double, double* %"V", i64 63
  store double %"V_0_22", double* %".1563"
  %".1565" = getelementptr inbounds double, double* %"V", i64 64
  store double              0x0, double* %".1565"
  %".1567" = getelementptr inbounds double, double* %"V", i64 65
  store double %"V_2_22", double* %".1567"
  %".1569" = getelementptr inbounds double, double* %"OM", i64 63
  store double              0x0, double* %".1569"
  %".1571" = getelementptr inbounds double, double* %"OM", i64 64
  store double %"qd_FB_R2", double* %".1571"
  %".1573" = getelementptr inbounds double, double* %"OM", i64 65
  store double              0x0, double* %".1573"
  %".1575" = getelementptr inbounds double, double* %"R", i64 189
  store double              0x0, double* %".1575"
  %".1577" = getelementptr inbounds double, double* %"R", i64 190
  store double %"S_FB_R2", double* %".1577"
  %".1579" = getelementptr inbounds double, double* %"R", i64 191
  store double %"C_FB_R2", double* %".1579"
  %".1581" = getelementptr inbounds double, double* %"R", i64 192
  store double 0x3ff0000000000000, double* %".1581"
  %".1583" = getelementptr inbounds double, double* %"R", i64 193
  store double              0x0, double* %".1583"
  %".1585" = getelementptr inbounds double, double* %"R", i64 194
  store double              0x0, double* %".1585"
  %".1587" = getelementptr inbounds double, double* %"R", i64 195
  store double              0x0, double* %".1587"
  %".1589" = getelementptr inbounds double, double* %"R", i64 196
  store double %"C_FB_R2", double* %".1589"
  %".1591" = getelementptr inbounds double, double* %"R", i64 197
  store double %".791", double* %".1591"
  %".1593" = getelementptr inbounds double, double* %"P", i64 66
  store double %"PT_trunk_com_x", double* %".1593"
  %".1595" = getelementptr inbounds double, double* %"P", i64 67
  store double %"dpt_trunk_com_y", double* %".1595"
  %".1597" = getelementptr inbounds double, double* %"P", i64 68
  store double %"PT_trunk_com_z", double* %".1597"
  %".1599" = getelementptr inbounds double, double* %"V", i64 66
  store double %"V_0_23", double* %".1599"
  %".1601" = getelementptr inbounds double, double* %"V", i64 67
  store double              0x0, double* %".1601"
  %".1603" = getelementptr inbounds double, double* %"V", i64 68
  store double %"V_2_23", double* %".1603"
  %".1605" = getelementptr inbounds double, double* %"OM", i64 66
  store double              0x0, double* %".1605"
  %".1607" = getelementptr inbounds double, double* %"OM", i64 67
  store double %"qd_FB_R2", double* %".1607"
  %".1609" = getelementptr inbounds double, double* %"OM", i64 68
  store double              0x0, double* %".1609"
  %".1611" = getelementptr inbounds double, double* %"R", i64 198
  store double %"C_FB_R2", double* %".1611"
  %".1613" = getelementptr inbounds double, double* %"R", i64 199
  store double              0x0, double* %".1613"
  %".1615" = getelementptr inbounds double, double* %"R", i64 200
  store double %"S_FB_R2", double* %".1615"
  %".1617" = getelementptr inbounds double, double* %"R", i64 201
  store double              0x0, double* %".1617"
  %".1619" = getelementptr inbounds double, double* %"R", i64 202
  store double 0x3ff0000000000000, double* %".1619"
  %".1621" = getelementptr inbounds double, double* %"R", i64 203
  store double              0x0, double* %".1621"
  %".1623" = getelementptr inbounds double, double* %"R", i64 204
  store double %".794", double* %".1623"
  %".1625" = getelementptr inbounds double, double* %"R", i64 205
  store double              0x0, double* %".1625"
  %".1627" = getelementptr inbounds double, double* %"R", i64 206
  store double %"C_FB_R2", double* %".1627"
  %".1629" = getelementptr inbounds double, double* %"P", i64 69
  store double %"PT_r_neck_x", double* %".1629"
  %".1631" = getelementptr inbounds double, double* %"P", i64 70
  store double %"dpt_r_neck_y", double* %".1631"
  %".1633" = getelementptr inbounds double, double* %"P", i64 71
  store double %"PT_r_neck_z", double* %".1633"
  %".1635" = getelementptr inbounds double, double* %"V", i64 69
  store double %"V_0_24", double* %".1635"
  %".1637" = getelementptr inbounds double, double* %"V", i64 70
  store double              0x0, double* %".1637"
  %".1639" = getelementptr inbounds double, double* %"V", i64 71
  store double %"V_2_24", double* %".1639"
  %".1641" = getelementptr inbounds double, double* %"OM", i64 69
  store double              0x0, double* %".1641"
  %".1643" = getelementptr inbounds double, double* %"OM", i64 70
  store double %"qd_FB_R2", double* %".1643"
  %".1645" = getelementptr inbounds double, double* %"OM", i64 71
  store double              0x0, double* %".1645"
  %".1647" = getelementptr inbounds double, double* %"R", i64 207
  store double %"C_FB_R2", double* %".1647"
  %".1649" = getelementptr inbounds double, double* %"R", i64 208
  store double              0x0, double* %".1649"
  %".1651" = getelementptr inbounds double, double* %"R", i64 209
  store double %"S_FB_R2", double* %".1651"
  %".1653" = getelementptr inbounds double, double* %"R", i64 210
  store double              0x0, double* %".1653"
  %".1655" = getelementptr inbounds double, double* %"R", i64 211
  store double 0x3ff0000000000000, double* %".1655"
  %".1657" = getelementptr inbounds double, double* %"R", i64 212
  store double              0x0, double* %".1657"
  %".1659" = getelementptr inbounds double, double* %"R", i64 213
  store double %".797", double* %".1659"
  %".1661" = getelementptr inbounds double, double* %"R", i64 214
  store double              0x0, double* %".1661"
  %".1663" = getelementptr inbounds double, double* %"R", i64 215
  store double %"C_FB_R2", double* %".1663"
  %".1665" = getelementptr inbounds double, double* %"P", i64 72
  store double %"PT_l_neck_x", double* %".1665"
  %".1667" = getelementptr inbounds double, double* %"P", i64 73
  store double %"dpt_l_neck_y", double* %".1667"
  %".1669" = getelementptr inbounds double, double* %"P", i64 74
  store double %"PT_l_neck_z", double* %".1669"
  %".1671" = getelementptr inbounds double, double* %"V", i64 72
  store double %"V_0_25", double* %".1671"
  %".1673" = getelementptr inbounds double, double* %"V", i64 73
  store double              0x0, double* %".1673"
  %".1675" = getelementptr inbounds double, double* %"V", i64 74
  store double %"V_2_25", double* %".1675"
  %".1677" = getelementptr inbounds double, double* %"OM", i64 72
  store double              0x0, double* %".1677"
  %".1679" = getelementptr inbounds double, double* %"OM", i64 73
  store double %"qd_FB_R2", double* %".1679"
  %".1681" = getelementptr inbounds double, double* %"OM", i64 74
  store double              0x0, double* %".1681"
  %".1683" = getelementptr inbounds double, double* %"R", i64 216
  store double %"C_FB_R2", double* %".1683"
  %".1685" = getelementptr inbounds double, double* %"R", i64 217
  store double              0x0, double* %".1685"
  %".1687" = getelementptr inbounds double, double* %"R", i64 218
  store double %"S_FB_R2", double* %".1687"
  %".1689" = getelementptr inbounds double, double* %"R", i64 219
  store double              0x0, double* %".1689"
  %".1691" = getelementptr inbounds double, double* %"R", i64 220
  store double 0x3ff0000000000000, double* %".1691"
  %".1693" = getelementptr inbounds double, double* %"R", i64 221
  store double              0x0, double* %".1693"
  %".1695" = getelementptr inbounds double, double* %"R", i64 222
  store double %".800", double* %".1695"
  %".1697" = getelementptr inbounds double, double* %"R", i64 223
  store double              0x0, double* %".1697"
  %".1699" = getelementptr inbounds double, double* %"R", i64 224
  store double %"C_FB_R2", double* %".1699"
  ret void
}

declare double @"llvm.cos.f64"(double %".1")

declare double @"llvm.sin.f64"(double %".1")
