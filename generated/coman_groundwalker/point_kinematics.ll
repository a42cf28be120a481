; ModuleID = "mbs_coman_groundwalker_point_kinematics_4520df19777faa3e"
target triple = "unknown-unknown-unknown"
target datalayout = ""

define void @"mbs_coman_groundwalker_point_kinematics_4520df19777faa3e"(double* noalias %"q", double* noalias %"trig", double* noalias %"qd", double* noalias %"params", double* noalias %"P", double* noalias %"R", double* noalias %"V", double* noalias %"OM") noinline nounwind
{
entry:
  %".10" = getelementptr inbounds double, double* %"trig", i64 11
  %"C_FB_R2" = load double, double* %".10"
  %".12" = getelementptr inbounds double, double* %"trig", i64 12
  %"C_RHipSag" = load double, double* %".12"
  %".14" = fmul double %"C_FB_R2", %"C_RHipSag"
  %".15" = getelementptr inbounds double, double* %"trig", i64 2
  %"S_FB_R2" = load double, double* %".15"
  %".17" = getelementptr inbounds double, double* %"trig", i64 3
  %"S_RHipSag" = load double, double* %".17"
  %".19" = fmul double %"S_FB_R2", %"S_RHipSag"
  %"W_RHipSag_00" = fsub double %".14", %".19"
  %".21" = fmul double %"C_FB_R2", %"S_RHipSag"
  %".22" = fmul double %"C_RHipSag", %"S_FB_R2"
  %"W_RHipSag_02" = fadd double %".21", %".22"
  %".24" = getelementptr inbounds double, double* %"trig", i64 13
  %"C_RKneeSag" = load double, double* %".24"
  %".26" = fmul double %"C_RKneeSag", %"W_RHipSag_00"
  %".27" = getelementptr inbounds double, double* %"trig", i64 4
  %"S_RKneeSag" = load double, double* %".27"
  %".29" = fmul double %"S_RKneeSag", %"W_RHipSag_02"
  %"W_RKneeSag_00" = fsub double %".26", %".29"
  %".31" = fmul double %"C_RKneeSag", %"W_RHipSag_02"
  %".32" = fmul double %"S_RKneeSag", %"W_RHipSag_00"
  %"W_RKneeSag_02" = fadd double %".31", %".32"
  %".34" = getelementptr inbounds double, double* %"trig", i64 14
  %"C_RAnkSag" = load double, double* %".34"
  %".36" = fmul double %"C_RAnkSag", %"W_RKneeSag_00"
  %".37" = getelementptr inbounds double, double* %"trig", i64 5
  %"S_RAnkSag" = load double, double* %".37"
  %".39" = fmul double %"S_RAnkSag", %"W_RKneeSag_02"
  %"W_RAnkSag_00" = fsub double %".36", %".39"
  %".41" = fmul double %"C_RAnkSag", %"W_RKneeSag_02"
  %".42" = fmul double %"S_RAnkSag", %"W_RKneeSag_00"
  %"W_RAnkSag_02" = fadd double %".41", %".42"
  %".44" = getelementptr inbounds double, double* %"q", i64 0
  %"q_FB_T1" = load double, double* %".44"
  %".46" = getelementptr inbounds double, double* %"params", i64 54
  %"d_RLowLeg_z" = load double, double* %".46"
  %".48" = getelementptr inbounds double, double* %"params", i64 41
  %"d_RThighLowLeg_z" = load double, double* %".48"
  %".50" = fadd double %"d_RLowLeg_z", %"d_RThighLowLeg_z"
  %".51" = fmul double %"W_RHipSag_02", %".50"
  %"P_RKneeSag_x" = fadd double %"q_FB_T1", %".51"
  %".53" = getelementptr inbounds double, double* %"params", i64 67
  %"d_RFootmot_z" = load double, double* %".53"
  %".55" = fmul double %"W_RKneeSag_02", %"d_RFootmot_z"
  %"P_RAnkSag_x" = fadd double %"P_RKneeSag_x", %".55"
  %".57" = getelementptr inbounds double, double* %"params", i64 351
  %"dpt_r_heel_x" = load double, double* %".57"
  %".59" = fmul double %"W_RAnkSag_00", %"dpt_r_heel_x"
  %".60" = fadd double %"P_RAnkSag_x", %".59"
  %".61" = getelementptr inbounds double, double* %"params", i64 353
  %"dpt_r_heel_z" = load double, double* %".61"
  %".63" = fmul double %"W_RAnkSag_02", %"dpt_r_heel_z"
  %"PT_r_heel_x" = fadd double %".60", %".63"
  %".65" = getelementptr inbounds double, double* %"params", i64 14
  %"d_RHipMot_y" = load double, double* %".65"
  %".67" = getelementptr inbounds double, double* %"params", i64 27
  %"d_RThighUpLeg_y" = load double, double* %".67"
  %"P_RKneeSag_y" = fadd double %"d_RHipMot_y", %"d_RThighUpLeg_y"
  %".70" = fsub double 0x8000000000000000, %"C_FB_R2"
  %".71" = fmul double %".70", %"S_RHipSag"
  %".72" = fmul double %"C_RHipSag", %"S_FB_R2"
  %"W_RHipSag_20" = fsub double %".71", %".72"
  %".74" = fmul double %"C_FB_R2", %"C_RHipSag"
  %".75" = fmul double %"S_FB_R2", %"S_RHipSag"
  %"W_RHipSag_22" = fsub double %".74", %".75"
  %".77" = fmul double %"C_RKneeSag", %"W_RHipSag_20"
  %".78" = fmul double %"S_RKneeSag", %"W_RHipSag_22"
  %"W_RKneeSag_20" = fsub double %".77", %".78"
  %".80" = fmul double %"C_RKneeSag", %"W_RHipSag_22"
  %".81" = fmul double %"S_RKneeSag", %"W_RHipSag_20"
  %"W_RKneeSag_22" = fadd double %".80", %".81"
  %".83" = fmul double %"C_RAnkSag", %"W_RKneeSag_20"
  %".84" = fmul double %"S_RAnkSag", %"W_RKneeSag_22"
  %"W_RAnkSag_20" = fsub double %".83", %".84"
  %".86" = fmul double %"C_RAnkSag", %"W_RKneeSag_22"
  %".87" = fmul double %"S_RAnkSag", %"W_RKneeSag_20"
  %"W_RAnkSag_22" = fadd double %".86", %".87"
  %".89" = getelementptr inbounds double, double* %"q", i64 1
  %"q_FB_T3" = load double, double* %".89"
  %".91" = fadd double %"d_RLowLeg_z", %"d_RThighLowLeg_z"
  %".92" = fmul double %"W_RHipSag_22", %".91"
  %"P_RKneeSag_z" = fadd double %"q_FB_T3", %".92"
  %".94" = fmul double %"W_RKneeSag_22", %"d_RFootmot_z"
  %"P_RAnkSag_z" = fadd double %"P_RKneeSag_z", %".94"
  %".96" = fmul double %"W_RAnkSag_20", %"dpt_r_heel_x"
  %".97" = fadd double %"P_RAnkSag_z", %".96"
  %".98" = fmul double %"W_RAnkSag_22", %"dpt_r_heel_z"
  %"PT_r_heel_z" = fadd double %".97", %".98"
  %".100" = getelementptr inbounds double, double* %"qd", i64 2
  %"qd_FB_R2" = load double, double* %".100"
  %".102" = getelementptr inbounds double, double* %"qd", i64 3
  %"qd_RHipSag" = load double, double* %".102"
  %"OM_RHipSag_y" = fadd double %"qd_FB_R2", %"qd_RHipSag"
  %".105" = getelementptr inbounds double, double* %"qd", i64 4
  %"qd_RKneeSag" = load double, double* %".105"
  %"OM_RKneeSag_y" = fadd double %"OM_RHipSag_y", %"qd_RKneeSag"
  %".108" = getelementptr inbounds double, double* %"qd", i64 0
  %"qd_FB_T1" = load double, double* %".108"
  %".110" = fmul double %"C_FB_R2", %"qd_FB_T1"
  %".111" = getelementptr inbounds double, double* %"qd", i64 1
  %"qd_FB_T3" = load double, double* %".111"
  %".113" = fmul double %"S_FB_R2", %"qd_FB_T3"
  %"V_FB_R2_x" = fsub double %".110", %".113"
  %".115" = fmul double %"C_FB_R2", %"qd_FB_T3"
  %".116" = fmul double %"S_FB_R2", %"qd_FB_T1"
  %"V_FB_R2_z" = fadd double %".115", %".116"
  %".118" = fmul double %"C_RHipSag", %"V_FB_R2_x"
  %".119" = fmul double %"S_RHipSag", %"V_FB_R2_z"
  %"V_RHipSag_x" = fsub double %".118", %".119"
  %".121" = fmul double %"C_RHipSag", %"V_FB_R2_z"
  %".122" = fmul double %"S_RHipSag", %"V_FB_R2_x"
  %"V_RHipSag_z" = fadd double %".121", %".122"
  %".124" = fadd double %"d_RLowLeg_z", %"d_RThighLowLeg_z"
  %".125" = fmul double %"OM_RHipSag_y", %".124"
  %".126" = fadd double %"V_RHipSag_x", %".125"
  %".127" = fmul double %"C_RKneeSag", %".126"
  %".128" = fmul double %"S_RKneeSag", %"V_RHipSag_z"
  %"V_RKneeSag_x" = fsub double %".127", %".128"
  %".130" = fmul double %"C_RKneeSag", %"V_RHipSag_z"
  %".131" = fadd double %"d_RLowLeg_z", %"d_RThighLowLeg_z"
  %".132" = fmul double %"OM_RHipSag_y", %".131"
  %".133" = fadd double %"V_RHipSag_x", %".132"
  %".134" = fmul double %"S_RKneeSag", %".133"
  %"V_RKneeSag_z" = fadd double %".130", %".134"
  %".136" = fmul double %"OM_RKneeSag_y", %"d_RFootmot_z"
  %".137" = fadd double %"V_RKneeSag_x", %".136"
  %".138" = fmul double %"C_RAnkSag", %".137"
  %".139" = fmul double %"S_RAnkSag", %"V_RKneeSag_z"
  %"V_RAnkSag_x" = fsub double %".138", %".139"
  %".141" = fmul double %"C_RAnkSag", %"V_RKneeSag_z"
  %".142" = fmul double %"OM_RKneeSag_y", %"d_RFootmot_z"
  %".143" = fadd double %"V_RKneeSag_x", %".142"
  %".144" = fmul double %"S_RAnkSag", %".143"
  %"V_RAnkSag_z" = fadd double %".141", %".144"
  %".146" = getelementptr inbounds double, double* %"qd", i64 5
  %"qd_RAnkSag" = load double, double* %".146"
  %"OM_RAnkSag_y" = fadd double %"OM_RKneeSag_y", %"qd_RAnkSag"
  %"WD_r_heel_x" = fmul double %"OM_RAnkSag_y", %"dpt_r_heel_z"
  %".150" = fsub double 0x8000000000000000, %"OM_RAnkSag_y"
  %"WD_r_heel_z" = fmul double %".150", %"dpt_r_heel_x"
  %".152" = fadd double %"V_RAnkSag_x", %"WD_r_heel_x"
  %".153" = fmul double %"W_RAnkSag_00", %".152"
  %".154" = fadd double %"V_RAnkSag_z", %"WD_r_heel_z"
  %".155" = fmul double %"W_RAnkSag_02", %".154"
  %"V_0" = fadd double %".153", %".155"
  %".157" = fadd double %"V_RAnkSag_x", %"WD_r_heel_x"
  %".158" = fmul double %"W_RAnkSag_20", %".157"
  %".159" = fadd double %"V_RAnkSag_z", %"WD_r_heel_z"
  %".160" = fmul double %"W_RAnkSag_22", %".159"
  %"V_2" = fadd double %".158", %".160"
  %".162" = getelementptr inbounds double, double* %"params", i64 354
  %"dpt_r_ball_x" = load double, double* %".162"
  %".164" = fmul double %"W_RAnkSag_00", %"dpt_r_ball_x"
  %".165" = fadd double %"P_RAnkSag_x", %".164"
  %".166" = getelementptr inbounds double, double* %"params", i64 356
  %"dpt_r_ball_z" = load double, double* %".166"
  %".168" = fmul double %"W_RAnkSag_02", %"dpt_r_ball_z"
  %"PT_r_ball_x" = fadd double %".165", %".168"
  %".170" = fmul double %"W_RAnkSag_20", %"dpt_r_ball_x"
  %".171" = fadd double %"P_RAnkSag_z", %".170"
  %".172" = fmul double %"W_RAnkSag_22", %"dpt_r_ball_z"
  %"PT_r_ball_z" = fadd double %".171", %".172"
  %"WD_r_ball_x" = fmul double %"OM_RAnkSag_y", %"dpt_r_ball_z"
  %".175" = fsub double 0x8000000000000000, %"OM_RAnkSag_y"
  %"WD_r_ball_z" = fmul double %".175", %"dpt_r_ball_x"
  %".177" = fadd double %"V_RAnkSag_x", %"WD_r_ball_x"
  %".178" = fmul double %"W_RAnkSag_00", %".177"
  %".179" = fadd double %"V_RAnkSag_z", %"WD_r_ball_z"
  %".180" = fmul double %"W_RAnkSag_02", %".179"
  %"V_0_2" = fadd double %".178", %".180"
  %".182" = fadd double %"V_RAnkSag_x", %"WD_r_ball_x"
  %".183" = fmul double %"W_RAnkSag_20", %".182"
  %".184" = fadd double %"V_RAnkSag_z", %"WD_r_ball_z"
  %".185" = fmul double %"W_RAnkSag_22", %".184"
  %"V_2_2" = fadd double %".183", %".185"
  %".187" = getelementptr inbounds double, double* %"params", i64 357
  %"dpt_r_sole_front_left_x" = load double, double* %".187"
  %".189" = fmul double %"W_RAnkSag_00", %"dpt_r_sole_front_left_x"
  %".190" = fadd double %"P_RAnkSag_x", %".189"
  %".191" = getelementptr inbounds double, double* %"params", i64 359
  %"dpt_r_sole_front_left_z" = load double, double* %".191"
  %".193" = fmul double %"W_RAnkSag_02", %"dpt_r_sole_front_left_z"
  %"PT_r_sole_front_left_x" = fadd double %".190", %".193"
  %".195" = getelementptr inbounds double, double* %"params", i64 358
  %"dpt_r_sole_front_left_y" = load double, double* %".195"
  %"PT_r_sole_front_left_y" = fadd double %"P_RKneeSag_y", %"dpt_r_sole_front_left_y"
  %".198" = fmul double %"W_RAnkSag_20", %"dpt_r_sole_front_left_x"
  %".199" = fadd double %"P_RAnkSag_z", %".198"
  %".200" = fmul double %"W_RAnkSag_22", %"dpt_r_sole_front_left_z"
  %"PT_r_sole_front_left_z" = fadd double %".199", %".200"
  %"WD_r_sole_front_left_x" = fmul double %"OM_RAnkSag_y", %"dpt_r_sole_front_left_z"
  %".203" = fsub double 0x8000000000000000, %"OM_RAnkSag_y"
  %"WD_r_sole_front_left_z" = fmul double %".203", %"dpt_r_sole_front_left_x"
  %".205" = fadd double %"V_RAnkSag_x", %"WD_r_sole_front_left_x"
  %".206" = fmul double %"W_RAnkSag_00", %".205"
  %".207" = fadd double %"V_RAnkSag_z", %"WD_r_sole_front_left_z"
  %".208" = fmul double %"W_RAnkSag_02", %".207"
  %"V_0_3" = fadd double %".206", %".208"
  %".210" = fadd double %"V_RAnkSag_x", %"WD_r_sole_front_left_x"
  %".211" = fmul double %"W_RAnkSag_20", %".210"
  %".212" = fadd double %"V_RAnkSag_z", %"WD_r_sole_front_left_z"
  %".213" = fmul double %"W_RAnkSag_22", %".212"
  %"V_2_3" = fadd double %".211", %".213"
  %".215" = getelementptr inbounds double, double* %"params", i64 360
  %"dpt_r_sole_front_right_x" = load double, double* %".215"
  %".217" = fmul double %"W_RAnkSag_00", %"dpt_r_sole_front_right_x"
  %".218" = fadd double %"P_RAnkSag_x", %".217"
  %".219" = getelementptr inbounds double, double* %"params", i64 362
  %"dpt_r_sole_front_right_z" = load double, double* %".219"
  %".221" = fmul double %"W_RAnkSag_02", %"dpt_r_sole_front_right_z"
  %"PT_r_sole_front_right_x" = fadd double %".218", %".221"
  %".223" = getelementptr inbounds double, double* %"params", i64 361
  %"dpt_r_sole_front_right_y" = load double, double* %".223"
  %"PT_r_sole_front_right_y" = fadd double %"P_RKneeSag_y", %"dpt_r_sole_front_right_y"
  %".226" = fmul double %"W_RAnkSag_20", %"dpt_r_sole_front_right_x"
  %".227" = fadd double %"P_RAnkSag_z", %".226"
  %".228" = fmul double %"W_RAnkSag_22", %"dpt_r_sole_front_right_z"
  %"PT_r_sole_front_right_z" = fadd double %".227", %".228"
  %"WD_r_sole_front_right_x" = fmul double %"OM_RAnkSag_y", %"dpt_r_sole_front_right_z"
  %".231" = fsub double 0x8000000000000000, %"OM_RAnkSag_y"
  %"WD_r_sole_front_right_z" = fmul double %".231", %"dpt_r_sole_front_right_x"
  %".233" = fadd double %"V_RAnkSag_x", %"WD_r_sole_front_right_x"
  %".234" = fmul double %"W_RAnkSag_00", %".233"
  %".235" = fadd double %"V_RAnkSag_z", %"WD_r_sole_front_right_z"
  %".236" = fmul double %"W_RAnkSag_02", %".235"
  %"V_0_4" = fadd double %".234", %".236"
  %".238" = fadd double %"V_RAnkSag_x", %"WD_r_sole_front_right_x"
  %".239" = fmul double %"W_RAnkSag_20", %".238"
  %".240" = fadd double %"V_RAnkSag_z", %"WD_r_sole_front_right_z"
  %".241" = fmul double %"W_RAnkSag_22", %".240"
  %"V_2_4" = fadd double %".239", %".241"
  %".243" = getelementptr inbounds double, double* %"params", i64 363
  %"dpt_r_sole_back_left_x" = load double, double* %".243"
  %".245" = fmul double %"W_RAnkSag_00", %"dpt_r_sole_back_left_x"
  %".246" = fadd double %"P_RAnkSag_x", %".245"
  %".247" = getelementptr inbounds double, double* %"params", i64 365
  %"dpt_r_sole_back_left_z" = load double, double* %".247"
  %".249" = fmul double %"W_RAnkSag_02", %"dpt_r_sole_back_left_z"
  %"PT_r_sole_back_left_x" = fadd double %".246", %".249"
  %".251" = getelementptr inbounds double, double* %"params", i64 364
  %"dpt_r_sole_back_left_y" = load double, double* %".251"
  %"PT_r_sole_back_left_y" = fadd double %"P_RKneeSag_y", %"dpt_r_sole_back_left_y"
  %".254" = fmul double %"W_RAnkSag_20", %"dpt_r_sole_back_left_x"
  %".255" = fadd double %"P_RAnkSag_z", %".254"
  %".256" = fmul double %"W_RAnkSag_22", %"dpt_r_sole_back_left_z"
  %"PT_r_sole_back_left_z" = fadd double %".255", %".256"
  %"WD_r_sole_back_left_x" = fmul double %"OM_RAnkSag_y", %"dpt_r_sole_back_left_z"
  %".259" = fsub double 0x8000000000000000, %"OM_RAnkSag_y"
  %"WD_r_sole_back_left_z" = fmul double %".259", %"dpt_r_sole_back_left_x"
  %".261" = fadd double %"V_RAnkSag_x", %"WD_r_sole_back_left_x"
  %".262" = fmul double %"W_RAnkSag_00", %".261"
  %".263" = fadd double %"V_RAnkSag_z", %"WD_r_sole_back_left_z"
  %".264" = fmul double %"W_RAnkSag_02", %".263"
  %"V_0_5" = fadd double %".262", %".264"
  %".266" = fadd double %"V_RAnkSag_x", %"WD_r_sole_back_left_x"
  %".267" = fmul double %"W_RAnkSag_20", %".266"
  %".268" = fadd double %"V_RAnkSag_z", %"WD_r_sole_back_left_z"
  %".269" = fmul double %"W_RAnkSag_22", %".268"
  %"V_2_5" = fadd double %".267", %".269"
  %".271" = getelementptr inbounds double, double* %"params", i64 366
  %"dpt_r_sole_back_right_x" = load double, double* %".271"
  %".273" = fmul double %"W_RAnkSag_00", %"dpt_r_sole_back_right_x"
  %".274" = fadd double %"P_RAnkSag_x", %".273"
  %".275" = getelementptr inbounds double, double* %"params", i64 368
  %"dpt_r_sole_back_right_z" = load double, double* %".275"
  %".277" = fmul double %"W_RAnkSag_02", %"dpt_r_sole_back_right_z"
  %"PT_r_sole_back_right_x" = fadd double %".274", %".277"
  %".279" = getelementptr inbounds double, double* %"params", i64 367
  %"dpt_r_sole_back_right_y" = load double, double* %".279"
  %"PT_r_sole_back_right_y" = fadd double %"P_RKneeSag_y", %"dpt_r_sole_back_right_y"
  %".282" = fmul double %"W_RAnkSag_20", %"dpt_r_sole_back_right_x"
  %".283" = fadd double %"P_RAnkSag_z", %".282"
  %".284" = fmul double %"W_RAnkSag_22", %"dpt_r_sole_back_right_z"
  %"PT_r_sole_back_right_z" = fadd double %".283", %".284"
  %"WD_r_sole_back_right_x" = fmul double %"OM_RAnkSag_y", %"dpt_r_sole_back_right_z"
  %".287" = fsub double 0x8000000000000000, %"OM_RAnkSag_y"
  %"WD_r_sole_back_right_z" = fmul double %".287", %"dpt_r_sole_back_right_x"
  %".289" = fadd double %"V_RAnkSag_x", %"WD_r_sole_back_right_x"
  %".290" = fmul double %"W_RAnkSag_00", %".289"
  %".291" = fadd double %"V_RAnkSag_z", %"WD_r_sole_back_right_z"
  %".292" = fmul double %"W_RAnkSag_02", %".291"
  %"V_0_6" = fadd double %".290", %".292"
  %".294" = fadd double %"V_RAnkSag_x", %"WD_r_sole_back_right_x"
  %".295" = fmul double %"W_RAnkSag_20", %".294"
  %".296" = fadd double %"V_RAnkSag_z", %"WD_r_sole_back_right_z"
  %".297" = fmul double %"W_RAnkSag_22", %".296"
  %"V_2_6" = fadd double %".295", %".297"
  %".299" = getelementptr inbounds double, double* %"params", i64 371
  %"dpt_r_sole_z" = load double, double* %".299"
  %".301" = fmul double %"W_RAnkSag_02", %"dpt_r_sole_z"
  %"PT_r_sole_x" = fadd double %"P_RAnkSag_x", %".301"
  %".303" = fmul double %"W_RAnkSag_22", %"dpt_r_sole_z"
  %"PT_r_sole_z" = fadd double %"P_RAnkSag_z", %".303"
  %"WD_r_sole_x" = fmul double %"OM_RAnkSag_y", %"dpt_r_sole_z"
  %".306" = fmul double %"V_RAnkSag_z", %"W_RAnkSag_02"
  %".307" = fadd double %"V_RAnkSag_x", %"WD_r_sole_x"
  %".308" = fmul double %"W_RAnkSag_00", %".307"
  %"V_0_7" = fadd double %".306", %".308"
  %".310" = fmul double %"V_RAnkSag_z", %"W_RAnkSag_22"
  %".311" = fadd double %"V_RAnkSag_x", %"WD_r_sole_x"
  %".312" = fmul double %"W_RAnkSag_20", %".311"
  %"V_2_7" = fadd double %".310", %".312"
  %".314" = getelementptr inbounds double, double* %"params", i64 374
  %"dpt_r_leg_ft_z" = load double, double* %".314"
  %".316" = fmul double %"W_RAnkSag_02", %"dpt_r_leg_ft_z"
  %"PT_r_leg_ft_x" = fadd double %"P_RAnkSag_x", %".316"
  %".318" = fmul double %"W_RAnkSag_22", %"dpt_r_leg_ft_z"
  %"PT_r_leg_ft_z" = fadd double %"P_RAnkSag_z", %".318"
  %"WD_r_leg_ft_x" = fmul double %"OM_RAnkSag_y", %"dpt_r_leg_ft_z"
  %".321" = fmul double %"V_RAnkSag_z", %"W_RAnkSag_02"
  %".322" = fadd double %"V_RAnkSag_x", %"WD_r_leg_ft_x"
  %".323" = fmul double %"W_RAnkSag_00", %".322"
  %"V_0_8" = fadd double %".321", %".323"
  %".325" = fmul double %"V_RAnkSag_z", %"W_RAnkSag_22"
  %".326" = fadd double %"V_RAnkSag_x", %"WD_r_leg_ft_x"
  %".327" = fmul double %"W_RAnkSag_20", %".326"
  %"V_2_8" = fadd double %".325", %".327"
  %".329" = fmul double %"V_RAnkSag_x", %"W_RAnkSag_00"
  %".330" = fmul double %"V_RAnkSag_z", %"W_RAnkSag_02"
  %"V_0_9" = fadd double %".329", %".330"
  %".332" = fmul double %"V_RAnkSag_x", %"W_RAnkSag_20"
  %".333" = fmul double %"V_RAnkSag_z", %"W_RAnkSag_22"
  %"V_2_9" = fadd double %".332", %".333"
  %".335" = getelementptr inbounds double, double* %"trig", i64 15
  %"C_LHipSag" = load double, double* %".335"
  %".337" = fmul double %"C_FB_R2", %"C_LHipSag"
  %".338" = getelementptr inbounds double, double* %"trig", i64 6
  %"S_LHipSag" = load double, double* %".338"
  %".340" = fmul double %"S_FB_R2", %"S_LHipSag"
  %"W_LHipSag_00" = fsub double %".337", %".340"
  %".342" = fmul double %"C_FB_R2", %"S_LHipSag"
  %".343" = fmul double %"C_LHipSag", %"S_FB_R2"
  %"W_LHipSag_02" = fadd double %".342", %".343"
  %".345" = getelementptr inbounds double, double* %"trig", i64 16
  %"C_LKneeSag" = load double, double* %".345"
  %".347" = fmul double %"C_LKneeSag", %"W_LHipSag_00"
  %".348" = getelementptr inbounds double, double* %"trig", i64 7
  %"S_LKneeSag" = load double, double* %".348"
  %".350" = fmul double %"S_LKneeSag", %"W_LHipSag_02"
  %"W_LKneeSag_00" = fsub double %".347", %".350"
  %".352" = fmul double %"C_LKneeSag", %"W_LHipSag_02"
  %".353" = fmul double %"S_LKneeSag", %"W_LHipSag_00"
  %"W_LKneeSag_02" = fadd double %".352", %".353"
  %".355" = getelementptr inbounds double, double* %"trig", i64 17
  %"C_LAnkSag" = load double, double* %".355"
  %".357" = fmul double %"C_LAnkSag", %"W_LKneeSag_00"
  %".358" = getelementptr inbounds double, double* %"trig", i64 8
  %"S_LAnkSag" = load double, double* %".358"
  %".360" = fmul double %"S_LAnkSag", %"W_LKneeSag_02"
  %"W_LAnkSag_00" = fsub double %".357", %".360"
  %".362" = fmul double %"C_LAnkSag", %"W_LKneeSag_02"
  %".363" = fmul double %"S_LAnkSag", %"W_LKneeSag_00"
  %"W_LAnkSag_02" = fadd double %".362", %".363"
  %".365" = getelementptr inbounds double, double* %"params", i64 132
  %"d_LLowLeg_z" = load double, double* %".365"
  %".367" = getelementptr inbounds double, double* %"params", i64 119
  %"d_LThighLowLeg_z" = load double, double* %".367"
  %".369" = fadd double %"d_LLowLeg_z", %"d_LThighLowLeg_z"
  %".370" = fmul double %"W_LHipSag_02", %".369"
  %"P_LKneeSag_x" = fadd double %"q_FB_T1", %".370"
  %".372" = getelementptr inbounds double, double* %"params", i64 145
  %"d_LFootmot_z" = load double, double* %".372"
  %".374" = fmul double %"W_LKneeSag_02", %"d_LFootmot_z"
  %"P_LAnkSag_x" = fadd double %"P_LKneeSag_x", %".374"
  %".376" = getelementptr inbounds double, double* %"params", i64 378
  %"dpt_l_heel_x" = load double, double* %".376"
  %".378" = fmul double %"W_LAnkSag_00", %"dpt_l_heel_x"
  %".379" = fadd double %"P_LAnkSag_x", %".378"
  %".380" = getelementptr inbounds double, double* %"params", i64 380
  %"dpt_l_heel_z" = load double, double* %".380"
  %".382" = fmul double %"W_LAnkSag_02", %"dpt_l_heel_z"
  %"PT_l_heel_x" = fadd double %".379", %".382"
  %".384" = getelementptr inbounds double, double* %"params", i64 92
  %"d_LHipMot_y" = load double, double* %".384"
  %".386" = getelementptr inbounds double, double* %"params", i64 105
  %"d_LThighUpLeg_y" = load double, double* %".386"
  %"P_LKneeSag_y" = fadd double %"d_LHipMot_y", %"d_LThighUpLeg_y"
  %".389" = fsub double 0x8000000000000000, %"C_FB_R2"
  %".390" = fmul double %".389", %"S_LHipSag"
  %".391" = fmul double %"C_LHipSag", %"S_FB_R2"
  %"W_LHipSag_20" = fsub double %".390", %".391"
  %".393" = fmul double %"C_FB_R2", %"C_LHipSag"
  %".394" = fmul double %"S_FB_R2", %"S_LHipSag"
  %"W_LHipSag_22" = fsub double %".393", %".394"
  %".396" = fmul double %"C_LKneeSag", %"W_LHipSag_20"
  %".397" = fmul double %"S_LKneeSag", %"W_LHipSag_22"
  %"W_LKneeSag_20" = fsub double %".396", %".397"
  %".399" = fmul double %"C_LKneeSag", %"W_LHipSag_22"
  %".400" = fmul double %"S_LKneeSag", %"W_LHipSag_20"
  %"W_LKneeSag_22" = fadd double %".399", %".400"
  %".402" = fmul double %"C_LAnkSag", %"W_LKneeSag_20"
  %".403" = fmul double %"S_LAnkSag", %"W_LKneeSag_22"
  %"W_LAnkSag_20" = fsub double %".402", %".403"
  %".405" = fmul double %"C_LAnkSag", %"W_LKneeSag_22"
  %".406" = fmul double %"S_LAnkSag", %"W_LKneeSag_20"
  %"W_LAnkSag_22" = fadd double %".405", %".406"
  %".408" = fadd double %"d_LLowLeg_z", %"d_LThighLowLeg_z"
  %".409" = fmul double %"W_LHipSag_22", %".408"
  %"P_LKneeSag_z" = fadd double %"q_FB_T3", %".409"
  %".411" = fmul double %"W_LKneeSag_22", %"d_LFootmot_z"
  %"P_LAnkSag_z" = fadd double %"P_LKneeSag_z", %".411"
  %".413" = fmul double %"W_LAnkSag_20", %"dpt_l_heel_x"
  %".414" = fadd double %"P_LAnkSag_z", %".413"
  %".415" = fmul double %"W_LAnkSag_22", %"dpt_l_heel_z"
  %"PT_l_heel_z" = fadd double %".414", %".415"
  %".417" = getelementptr inbounds double, double* %"qd", i64 6
  %"qd_LHipSag" = load double, double* %".417"
  %"OM_LHipSag_y" = fadd double %"qd_FB_R2", %"qd_LHipSag"
  %".420" = getelementptr inbounds double, double* %"qd", i64 7
  %"qd_LKneeSag" = load double, double* %".420"
  %"OM_LKneeSag_y" = fadd double %"OM_LHipSag_y", %"qd_LKneeSag"
  %".423" = fmul double %"C_LHipSag", %"V_FB_R2_x"
  %".424" = fmul double %"S_LHipSag", %"V_FB_R2_z"
  %"V_LHipSag_x" = fsub double %".423", %".424"
  %".426" = fmul double %"C_LHipSag", %"V_FB_R2_z"
  %".427" = fmul double %"S_LHipSag", %"V_FB_R2_x"
  %"V_LHipSag_z" = fadd double %".426", %".427"
  %".429" = fadd double %"d_LLowLeg_z", %"d_LThighLowLeg_z"
  %".430" = fmul double %"OM_LHipSag_y", %".429"
  %".431" = fadd double %"V_LHipSag_x", %".430"
  %".432" = fmul double %"C_LKneeSag", %".431"
  %".433" = fmul double %"S_LKneeSag", %"V_LHipSag_z"
  %"V_LKneeSag_x" = fsub double %".432", %".433"
  %".435" = fmul double %"C_LKneeSag", %"V_LHipSag_z"
  %".436" = fadd double %"d_LLowLeg_z", %"d_LThighLowLeg_z"
  %".437" = fmul double %"OM_LHipSag_y", %".436"
  %".438" = fadd double %"V_LHipSag_x", %".437"
  %".439" = fmul double %"S_LKneeSag", %".438"
  %"V_LKneeSag_z" = fadd double %".435", %".439"
  %".441" = fmul double %"OM_LKneeSag_y", %"d_LFootmot_z"
  %".442" = fadd double %"V_LKneeSag_x", %".441"
  %".443" = fmul double %"C_LAnkSag", %".442"
  %".444" = fmul double %"S_LAnkSag", %"V_LKneeSag_z"
  %"V_LAnkSag_x" = fsub double %".443", %".444"
  %".446" = fmul double %"C_LAnkSag", %"V_LKneeSag_z"
  %".447" = fmul double %"OM_LKneeSag_y", %"d_LFootmot_z"
  %".448" = fadd double %"V_LKneeSag_x", %".447"
  %".449" = fmul double %"S_LAnkSag", %".448"
  %"V_LAnkSag_z" = fadd double %".446", %".449"
  %".451" = getelementptr inbounds double, double* %"qd", i64 8
  %"qd_LAnkSag" = load double, double* %".451"
  %"OM_LAnkSag_y" = fadd double %"OM_LKneeSag_y", %"qd_LAnkSag"
  %"WD_l_heel_x" = fmul double %"OM_LAnkSag_y", %"dpt_l_heel_z"
  %".455" = fsub double 0x8000000000000000, %"OM_LAnkSag_y"
  %"WD_l_heel_z" = fmul double %".455", %"dpt_l_heel_x"
  %".457" = fadd double %"V_LAnkSag_x", %"WD_l_heel_x"
  %".458" = fmul double %"W_LAnkSag_00", %".457"
  %".459" = fadd double %"V_LAnkSag_z", %"WD_l_heel_z"
  %".460" = fmul double %"W_LAnkSag_02", %".459"
  %"V_0_10" = fadd double %".458", %".460"
  %".462" = fadd double %"V_LAnkSag_x", %"WD_l_heel_x"
  %".463" = fmul double %"W_LAnkSag_20", %".462"
  %".464" = fadd double %"V_LAnkSag_z", %"WD_l_heel_z"
  %".465" = fmul double %"W_LAnkSag_22", %".464"
  %"V_2_10" = fadd double %".463", %".465"
  %".467" = getelementptr inbounds double, double* %"params", i64 381
  %"dpt_l_ball_x" = load double, double* %".467"
  %".469" = fmul double %"W_LAnkSag_00", %"dpt_l_ball_x"
  %".470" = fadd double %"P_LAnkSag_x", %".469"
  %".471" = getelementptr inbounds double, double* %"params", i64 383
  %"dpt_l_ball_z" = load double, double* %".471"
  %".473" = fmul double %"W_LAnkSag_02", %"dpt_l_ball_z"
  %"PT_l_ball_x" = fadd double %".470", %".473"
  %".475" = fmul double %"W_LAnkSag_20", %"dpt_l_ball_x"
  %".476" = fadd double %"P_LAnkSag_z", %".475"
  %".477" = fmul double %"W_LAnkSag_22", %"dpt_l_ball_z"
  %"PT_l_ball_z" = fadd double %".476", %".477"
  %"WD_l_ball_x" = fmul double %"OM_LAnkSag_y", %"dpt_l_ball_z"
  %".480" = fsub double 0x8000000000000000, %"OM_LAnkSag_y"
  %"WD_l_ball_z" = fmul double %".480", %"dpt_l_ball_x"
  %".482" = fadd double %"V_LAnkSag_x", %"WD_l_ball_x"
  %".483" = fmul double %"W_LAnkSag_00", %".482"
  %".484" = fadd double %"V_LAnkSag_z", %"WD_l_ball_z"
  %".485" = fmul double %"W_LAnkSag_02", %".484"
  %"V_0_11" = fadd double %".483", %".485"
  %".487" = fadd double %"V_LAnkSag_x", %"WD_l_ball_x"
  %".488" = fmul double %"W_LAnkSag_20", %".487"
  %".489" = fadd double %"V_LAnkSag_z", %"WD_l_ball_z"
  %".490" = fmul double %"W_LAnkSag_22", %".489"
  %"V_2_11" = fadd double %".488", %".490"
  %".492" = getelementptr inbounds double, double* %"params", i64 384
  %"dpt_l_sole_front_left_x" = load double, double* %".492"
  %".494" = fmul double %"W_LAnkSag_00", %"dpt_l_sole_front_left_x"
  %".495" = fadd double %"P_LAnkSag_x", %".494"
  %".496" = getelementptr inbounds double, double* %"params", i64 386
  %"dpt_l_sole_front_left_z" = load double, double* %".496"
  %".498" = fmul double %"W_LAnkSag_02", %"dpt_l_sole_front_left_z"
  %"PT_l_sole_front_left_x" = fadd double %".495", %".498"
  %".500" = getelementptr inbounds double, double* %"params", i64 385
  %"dpt_l_sole_front_left_y" = load double, double* %".500"
  %"PT_l_sole_front_left_y" = fadd double %"P_LKneeSag_y", %"dpt_l_sole_front_left_y"
  %".503" = fmul double %"W_LAnkSag_20", %"dpt_l_sole_front_left_x"
  %".504" = fadd double %"P_LAnkSag_z", %".503"
  %".505" = fmul double %"W_LAnkSag_22", %"dpt_l_sole_front_left_z"
  %"PT_l_sole_front_left_z" = fadd double %".504", %".505"
  %"WD_l_sole_front_left_x" = fmul double %"OM_LAnkSag_y", %"dpt_l_sole_front_left_z"
  %".508" = fsub double 0x8000000000000000, %"OM_LAnkSag_y"
  %"WD_l_sole_front_left_z" = fmul double %".508", %"dpt_l_sole_front_left_x"
  %".510" = fadd double %"V_LAnkSag_x", %"WD_l_sole_front_left_x"
  %".511" = fmul double %"W_LAnkSag_00", %".510"
  %".512" = fadd double %"V_LAnkSag_z", %"WD_l_sole_front_left_z"
  %".513" = fmul double %"W_LAnkSag_02", %".512"
  %"V_0_12" = fadd double %".511", %".513"
  %".515" = fadd double %"V_LAnkSag_x", %"WD_l_sole_front_left_x"
  %".516" = fmul double %"W_LAnkSag_20", %".515"
  %".517" = fadd double %"V_LAnkSag_z", %"WD_l_sole_front_left_z"
  %".518" = fmul double %"W_LAnkSag_22", %".517"
  %"V_2_12" = fadd double %".516", %".518"
  %".520" = getelementptr inbounds double, double* %"params", i64 387
  %"dpt_l_sole_front_right_x" = load double, double* %".520"
  %".522" = fmul double %"W_LAnkSag_00", %"dpt_l_sole_front_right_x"
  %".523" = fadd double %"P_LAnkSag_x", %".522"
  %".524" = getelementptr inbounds double, double* %"params", i64 389
  %"dpt_l_sole_front_right_z" = load double, double* %".524"
  %".526" = fmul double %"W_LAnkSag_02", %"dpt_l_sole_front_right_z"
  %"PT_l_sole_front_right_x" = fadd double %".523", %".526"
  %".528" = getelementptr inbounds double, double* %"params", i64 388
  %"dpt_l_sole_front_right_y" = load double, double* %".528"
  %"PT_l_sole_front_right_y" = fadd double %"P_LKneeSag_y", %"dpt_l_sole_front_right_y"
  %".531" = fmul double %"W_LAnkSag_20", %"dpt_l_sole_front_right_x"
  %".532" = fadd double %"P_LAnkSag_z", %".531"
  %".533" = fmul double %"W_LAnkSag_22", %"dpt_l_sole_front_right_z"
  %"PT_l_sole_front_right_z" = fadd double %".532", %".533"
  %"WD_l_sole_front_right_x" = fmul double %"OM_LAnkSag_y", %"dpt_l_sole_front_right_z"
  %".536" = fsub double 0x8000000000000000, %"OM_LAnkSag_y"
  %"WD_l_sole_front_right_z" = fmul double %".536", %"dpt_l_sole_front_right_x"
  %".538" = fadd double %"V_LAnkSag_x", %"WD_l_sole_front_right_x"
  %".539" = fmul double %"W_LAnkSag_00", %".538"
  %".540" = fadd double %"V_LAnkSag_z", %"WD_l_sole_front_right_z"
  %".541" = fmul double %"W_LAnkSag_02", %".540"
  %"V_0_13" = fadd double %".539", %".541"
  %".543" = fadd double %"V_LAnkSag_x", %"WD_l_sole_front_right_x"
  %".544" = fmul double %"W_LAnkSag_20", %".543"
  %".545" = fadd double %"V_LAnkSag_z", %"WD_l_sole_front_right_z"
  %".546" = fmul double %"W_LAnkSag_22", %".545"
  %"V_2_13" = fadd double %".544", %".546"
  %".548" = getelementptr inbounds double, double* %"params", i64 390
  %"dpt_l_sole_back_left_x" = load double, double* %".548"
  %".550" = fmul double %"W_LAnkSag_00", %"dpt_l_sole_back_left_x"
  %".551" = fadd double %"P_LAnkSag_x", %".550"
  %".552" = getelementptr inbounds double, double* %"params", i64 392
  %"dpt_l_sole_back_left_z" = load double, double* %".552"
  %".554" = fmul double %"W_LAnkSag_02", %"dpt_l_sole_back_left_z"
  %"PT_l_sole_back_left_x" = fadd double %".551", %".554"
  %".556" = getelementptr inbounds double, double* %"params", i64 391
  %"dpt_l_sole_back_left_y" = load double, double* %".556"
  %"PT_l_sole_back_left_y" = fadd double %"P_LKneeSag_y", %"dpt_l_sole_back_left_y"
  %".559" = fmul double %"W_LAnkSag_20", %"dpt_l_sole_back_left_x"
  %".560" = fadd double %"P_LAnkSag_z", %".559"
  %".561" = fmul double %"W_LAnkSag_22", %"dpt_l_sole_back_left_z"
  %"PT_l_sole_back_left_z" = fadd double %".560", %".561"
  %"WD_l_sole_back_left_x" = fmul double %"OM_LAnkSag_y", %"dpt_l_sole_back_left_z"
  %".564" = fsub double 0x8000000000000000, %"OM_LAnkSag_y"
  %"WD_l_sole_back_left_z" = fmul double %".564", %"dpt_l_sole_back_left_x"
  %".566" = fadd double %"V_LAnkSag_x", %"WD_l_sole_back_left_x"
  %".567" = fmul double %"W_LAnkSag_00", %".566"
  %".568" = fadd double %"V_LAnkSag_z", %"WD_l_sole_back_left_z"
  %".569" = fmul double %"W_LAnkSag_02", %".568"
  %"V_0_14" = fadd double %".567", %".569"
  %".571" = fadd double %"V_LAnkSag_x", %"WD_l_sole_back_left_x"
  %".572" = fmul double %"W_LAnkSag_20", %".571"
  %".573" = fadd double %"V_LAnkSag_z", %"WD_l_sole_back_left_z"
  %".574" = fmul double %"W_LAnkSag_22", %".573"
  %"V_2_14" = fadd double %".572", %".574"
  %".576" = getelementptr inbounds double, double* %"params", i64 393
  %"dpt_l_sole_back_right_x" = load double, double* %".576"
  %".578" = fmul double %"W_LAnkSag_00", %"dpt_l_sole_back_right_x"
  %".579" = fadd double %"P_LAnkSag_x", %".578"
  %".580" = getelementptr inbounds double, double* %"params", i64 395
  %"dpt_l_sole_back_right_z" = load double, double* %".580"
  %".582" = fmul double %"W_LAnkSag_02", %"dpt_l_sole_back_right_z"
  %"PT_l_sole_back_right_x" = fadd double %".579", %".582"
  %".584" = getelementptr inbounds double, double* %"params", i64 394
  %"dpt_l_sole_back_right_y" = load double, double* %".584"
  %"PT_l_sole_back_right_y" = fadd double %"P_LKneeSag_y", %"dpt_l_sole_back_right_y"
  %".587" = fmul double %"W_LAnkSag_20", %"dpt_l_sole_back_right_x"
  %".588" = fadd double %"P_LAnkSag_z", %".587"
  %".589" = fmul double %"W_LAnkSag_22", %"dpt_l_sole_back_right_z"
  %"PT_l_sole_back_right_z" = fadd double %".588", %".589"
  %"WD_l_sole_back_right_x" = fmul double %"OM_LAnkSag_y", %"dpt_l_sole_back_right_z"
  %".592" = fsub double 0x8000000000000000, %"OM_LAnkSag_y"
  %"WD_l_sole_back_right_z" = fmul double %".592", %"dpt_l_sole_back_right_x"
  %".594" = fadd double %"V_LAnkSag_x", %"WD_l_sole_back_right_x"
  %".595" = fmul double %"W_LAnkSag_00", %".594"
  %".596" = fadd double %"V_LAnkSag_z", %"WD_l_sole_back_right_z"
  %".597" = fmul double %"W_LAnkSag_02", %".596"
  %"V_0_15" = fadd double %".595", %".597"
  %".599" = fadd double %"V_LAnkSag_x", %"WD_l_sole_back_right_x"
  %".600" = fmul double %"W_LAnkSag_20", %".599"
  %".601" = fadd double %"V_LAnkSag_z", %"WD_l_sole_back_right_z"
  %".602" = fmul double %"W_LAnkSag_22", %".601"
  %"V_2_15" = fadd double %".600", %".602"
  %".604" = getelementptr inbounds double, double* %"params", i64 398
  %"dpt_l_sole_z" = load double, double* %".604"
  %".606" = fmul double %"W_LAnkSag_02", %"dpt_l_sole_z"
  %"PT_l_sole_x" = fadd double %"P_LAnkSag_x", %".606"
  %".608" = fmul double %"W_LAnkSag_22", %"dpt_l_sole_z"
  %"PT_l_sole_z" = fadd double %"P_LAnkSag_z", %".608"
  %"WD_l_sole_x" = fmul double %"OM_LAnkSag_y", %"dpt_l_sole_z"
  %".611" = fmul double %"V_LAnkSag_z", %"W_LAnkSag_02"
  %".612" = fadd double %"V_LAnkSag_x", %"WD_l_sole_x"
  %".613" = fmul double %"W_LAnkSag_00", %".612"
  %"V_0_16" = fadd double %".611", %".613"
  %".615" = fmul double %"V_LAnkSag_z", %"W_LAnkSag_22"
  %".616" = fadd double %"V_LAnkSag_x", %"WD_l_sole_x"
  %".617" = fmul double %"W_LAnkSag_20", %".616"
  %"V_2_16" = fadd double %".615", %".617"
  %".619" = getelementptr inbounds double, double* %"params", i64 401
  %"dpt_l_leg_ft_z" = load double, double* %".619"
  %".621" = fmul double %"W_LAnkSag_02", %"dpt_l_leg_ft_z"
  %"PT_l_leg_ft_x" = fadd double %"P_LAnkSag_x", %".621"
  %".623" = fmul double %"W_LAnkSag_22", %"dpt_l_leg_ft_z"
  %"PT_l_leg_ft_z" = fadd double %"P_LAnkSag_z", %".623"
  %"WD_l_leg_ft_x" = fmul double %"OM_LAnkSag_y", %"dpt_l_leg_ft_z"
  %".626" = fmul double %"V_LAnkSag_z", %"W_LAnkSag_02"
  %".627" = fadd double %"V_LAnkSag_x", %"WD_l_leg_ft_x"
  %".628" = fmul double %"W_LAnkSag_00", %".627"
  %"V_0_17" = fadd double %".626", %".628"
  %".630" = fmul double %"V_LAnkSag_z", %"W_LAnkSag_22"
  %".631" = fadd double %"V_LAnkSag_x", %"WD_l_leg_ft_x"
  %".632" = fmul double %"W_LAnkSag_20", %".631"
  %"V_2_17" = fadd double %".630", %".632"
  %".634" = fmul double %"V_LAnkSag_x", %"W_LAnkSag_00"
  %".635" = fmul double %"V_LAnkSag_z", %"W_LAnkSag_02"
  %"V_0_18" = fadd double %".634", %".635"
  %".637" = fmul double %"V_LAnkSag_x", %"W_LAnkSag_20"
  %".638" = fmul double %"V_LAnkSag_z", %"W_LAnkSag_22"
  %"V_2_18" = fadd double %".637", %".638"
  %"PT_r_hip_y" = fadd double %"d_RHipMot_y", %"d_RThighUpLeg_y"
  %".641" = fmul double %"V_RHipSag_x", %"W_RHipSag_00"
  %".642" = fmul double %"V_RHipSag_z", %"W_RHipSag_02"
  %"V_0_19" = fadd double %".641", %".642"
  %".644" = fmul double %"V_RHipSag_x", %"W_RHipSag_20"
  %".645" = fmul double %"V_RHipSag_z", %"W_RHipSag_22"
  %"V_2_19" = fadd double %".644", %".645"
  %"PT_l_hip_y" = fadd double %"d_LHipMot_y", %"d_LThighUpLeg_y"
  %".648" = fmul double %"V_LHipSag_x", %"W_LHipSag_00"
  %".649" = fmul double %"V_LHipSag_z", %"W_LHipSag_02"
  %"V_0_20" = fadd double %".648", %".649"
  %".651" = fmul double %"V_LHipSag_x", %"W_LHipSag_20"
  %".652" = fmul double %"V_LHipSag_z", %"W_LHipSag_22"
  %"V_2_20" = fadd double %".651", %".652"
  %".654" = fmul double %"C_FB_R2", %"V_FB_R2_x"
  %".655" = fmul double %"S_FB_R2", %"V_FB_R2_z"
  %"V_0_21" = fadd double %".654", %".655"
  %".657" = fmul double %"C_FB_R2", %"V_FB_R2_z"
  %".658" = fmul double %"S_FB_R2", %"V_FB_R2_x"
  %"V_2_21" = fsub double %".657", %".658"
  %".660" = getelementptr inbounds double, double* %"params", i64 312
  %"d_imu_link_x" = load double, double* %".660"
  %".662" = fmul double %"C_FB_R2", %"d_imu_link_x"
  %".663" = fadd double %"q_FB_T1", %".662"
  %".664" = getelementptr inbounds double, double* %"params", i64 314
  %"d_imu_link_z" = load double, double* %".664"
  %".666" = fmul double %"S_FB_R2", %"d_imu_link_z"
  %"PT_imu_x" = fadd double %".663", %".666"
  %".668" = fmul double %"C_FB_R2", %"d_imu_link_z"
  %".669" = fadd double %"q_FB_T3", %".668"
  %".670" = fmul double %"S_FB_R2", %"d_imu_link_x"
  %"PT_imu_z" = fsub double %".669", %".670"
  %"WD_imu_x" = fmul double %"d_imu_link_z", %"qd_FB_R2"
  %".673" = fsub double 0x8000000000000000, %"d_imu_link_x"
  %"WD_imu_z" = fmul double %".673", %"qd_FB_R2"
  %".675" = fadd double %"V_FB_R2_x", %"WD_imu_x"
  %".676" = fmul double %"C_FB_R2", %".675"
  %".677" = fadd double %"V_FB_R2_z", %"WD_imu_z"
  %".678" = fmul double %"S_FB_R2", %".677"
  %"V_0_22" = fadd double %".676", %".678"
  %".680" = fadd double %"V_FB_R2_z", %"WD_imu_z"
  %".681" = fmul double %"C_FB_R2", %".680"
  %".682" = fadd double %"V_FB_R2_x", %"WD_imu_x"
  %".683" = fmul double %"S_FB_R2", %".682"
  %"V_2_22" = fsub double %".681", %".683"
  %".685" = getelementptr inbounds double, double* %"params", i64 169
  %"d_DWL_x" = load double, double* %".685"
  %".687" = getelementptr inbounds double, double* %"params", i64 417
  %"dpt_trunk_com_x" = load double, double* %".687"
  %"d_trunk_com_x" = fadd double %"d_DWL_x", %"dpt_trunk_com_x"
  %".690" = getelementptr inbounds double, double* %"params", i64 171
  %"d_DWL_z" = load double, double* %".690"
  %".692" = getelementptr inbounds double, double* %"params", i64 197
  %"d_DWYTorso_z" = load double, double* %".692"
  %".694" = fadd double %"d_DWL_z", %"d_DWYTorso_z"
  %".695" = getelementptr inbounds double, double* %"params", i64 419
  %"dpt_trunk_com_z" = load double, double* %".695"
  %"d_trunk_com_z" = fadd double %".694", %"dpt_trunk_com_z"
  %".698" = fmul double %"C_FB_R2", %"d_trunk_com_x"
  %".699" = fadd double %"q_FB_T1", %".698"
  %".700" = fmul double %"S_FB_R2", %"d_trunk_com_z"
  %"PT_trunk_com_x" = fadd double %".699", %".700"
  %".702" = fmul double %"C_FB_R2", %"d_trunk_com_z"
  %".703" = fadd double %"q_FB_T3", %".702"
  %".704" = fmul double %"S_FB_R2", %"d_trunk_com_x"
  %"PT_trunk_com_z" = fsub double %".703", %".704"
  %"WD_trunk_com_x" = fmul double %"d_trunk_com_z", %"qd_FB_R2"
  %".707" = fsub double 0x8000000000000000, %"d_trunk_com_x"
  %"WD_trunk_com_z" = fmul double %".707", %"qd_FB_R2"
  %".709" = fadd double %"V_FB_R2_x", %"WD_trunk_com_x"
  %".710" = fmul double %"C_FB_R2", %".709"
  %".711" = fadd double %"V_FB_R2_z", %"WD_trunk_com_z"
  %".712" = fmul double %"S_FB_R2", %".711"
  %"V_0_23" = fadd double %".710", %".712"
  %".714" = fadd double %"V_FB_R2_z", %"WD_trunk_com_z"
  %".715" = fmul double %"C_FB_R2", %".714"
  %".716" = fadd double %"V_FB_R2_x", %"WD_trunk_com_x"
  %".717" = fmul double %"S_FB_R2", %".716"
  %"V_2_23" = fsub double %".715", %".717"
  %".719" = getelementptr inbounds double, double* %"params", i64 420
  %"dpt_r_neck_x" = load double, double* %".719"
  %"d_r_neck_x" = fadd double %"d_DWL_x", %"dpt_r_neck_x"
  %".722" = fadd double %"d_DWL_z", %"d_DWYTorso_z"
  %".723" = getelementptr inbounds double, double* %"params", i64 422
  %"dpt_r_neck_z" = load double, double* %".723"
  %"d_r_neck_z" = fadd double %".722", %"dpt_r_neck_z"
  %".726" = fmul double %"C_FB_R2", %"d_r_neck_x"
  %".727" = fadd double %"q_FB_T1", %".726"
  %".728" = fmul double %"S_FB_R2", %"d_r_neck_z"
  %"PT_r_neck_x" = fadd double %".727", %".728"
  %".730" = fmul double %"C_FB_R2", %"d_r_neck_z"
  %".731" = fadd double %"q_FB_T3", %".730"
  %".732" = fmul double %"S_FB_R2", %"d_r_neck_x"
  %"PT_r_neck_z" = fsub double %".731", %".732"
  %"WD_r_neck_x" = fmul double %"d_r_neck_z", %"qd_FB_R2"
  %".735" = fsub double 0x8000000000000000, %"d_r_neck_x"
  %"WD_r_neck_z" = fmul double %".735", %"qd_FB_R2"
  %".737" = fadd double %"V_FB_R2_x", %"WD_r_neck_x"
  %".738" = fmul double %"C_FB_R2", %".737"
  %".739" = fadd double %"V_FB_R2_z", %"WD_r_neck_z"
  %".740" = fmul double %"S_FB_R2", %".739"
  %"V_0_24" = fadd double %".738", %".740"
  %".742" = fadd double %"V_FB_R2_z", %"WD_r_neck_z"
  %".743" = fmul double %"C_FB_R2", %".742"
  %".744" = fadd double %"V_FB_R2_x", %"WD_r_neck_x"
  %".745" = fmul double %"S_FB_R2", %".744"
  %"V_2_24" = fsub double %".743", %".745"
  %".747" = getelementptr inbounds double, double* %"params", i64 423
  %"dpt_l_neck_x" = load double, double* %".747"
  %"d_l_neck_x" = fadd double %"d_DWL_x", %"dpt_l_neck_x"
  %".750" = fadd double %"d_DWL_z", %"d_DWYTorso_z"
  %".751" = getelementptr inbounds double, double* %"params", i64 425
  %"dpt_l_neck_z" = load double, double* %".751"
  %"d_l_neck_z" = fadd double %".750", %"dpt_l_neck_z"
  %".754" = fmul double %"C_FB_R2", %"d_l_neck_x"
  %".755" = fadd double %"q_FB_T1", %".754"
  %".756" = fmul double %"S_FB_R2", %"d_l_neck_z"
  %"PT_l_neck_x" = fadd double %".755", %".756"
  %".758" = fmul double %"C_FB_R2", %"d_l_neck_z"
  %".759" = fadd double %"q_FB_T3", %".758"
  %".760" = fmul double %"S_FB_R2", %"d_l_neck_x"
  %"PT_l_neck_z" = fsub double %".759", %".760"
  %"WD_l_neck_x" = fmul double %"d_l_neck_z", %"qd_FB_R2"
  %".763" = fsub double 0x8000000000000000, %"d_l_neck_x"
  %"WD_l_neck_z" = fmul double %".763", %"qd_FB_R2"
  %".765" = fadd double %"V_FB_R2_x", %"WD_l_neck_x"
  %".766" = fmul double %"C_FB_R2", %".765"
  %".767" = fadd double %"V_FB_R2_z", %"WD_l_neck_z"
  %".768" = fmul double %"S_FB_R2", %".767"
  %"V_0_25" = fadd double %".766", %".768"
  %".770" = fadd double %"V_FB_R2_z", %"WD_l_neck_z"
  %".771" = fmul double %"C_FB_R2", %".770"
  %".772" = fadd double %"V_FB_R2_x", %"WD_l_neck_x"
  %".773" = fmul double %"S_FB_R2", %".772"
  %"V_2_25" = fsub double %".771", %".773"
  %".775" = fsub double 0x8000000000000000, %"S_FB_R2"
  %".776" = getelementptr inbounds double, double* %"params", i64 313
  %"d_imu_link_y" = load double, double* %".776"
  %".778" = fsub double 0x8000000000000000, %"S_FB_R2"
  %".779" = getelementptr inbounds double, double* %"params", i64 418
  %"dpt_trunk_com_y" = load double, double* %".779"
  %".781" = fsub double 0x8000000000000000, %"S_FB_R2"
  %".782" = getelementptr inbounds double, double* %"params", i64 421
  %"dpt_r_neck_y" = load double, double* %".782"
  %".784" = fsub double 0x8000000000000000, %"S_FB_R2"
  %".785" = getelementptr inbounds double, double* %"params", i64 424
  %"dpt_l_neck_y" = load double, double* %".785"
  %".787" = fsub double 0x8000000000000000, %"S_FB_R2"
  %".788" = getelementptr inbounds double, double* %"P", i64 0
  store double %"PT_r_heel_x", double* %".788"
  %".790" = getelementptr inbounds double, double* %"P", i64 1
  store double %"P_RKneeSag_y", double* %".790"
  %".792" = getelementptr inbounds double, double* %"P", i64 2
  store double %"PT_r_heel_z", double* %".792"
  %".794" = getelementptr inbounds double, double* %"V", i64 0
  store double %"V_0", double* %".794"
  %".796" = getelementptr inbounds double, double* %"V", i64 1
  store double              0x0, double* %".796"
  %".798" = getelementptr inbounds double, double* %"V", i64 2
  store double %"V_2", double* %".798"
  %".800" = getelementptr inbounds double, double* %"OM", i64 0
  store double              0x0, double* %".800"
  %".802" = getelementptr inbounds double, double* %"OM", i64 1
  store double %"OM_RAnkSag_y", double* %".802"
  %".804" = getelementptr inbounds double, double* %"OM", i64 2
  store double              0x0, double* %".804"
  %".806" = getelementptr inbounds double, double* %"R", i64 0
  store double %"W_RAnkSag_00", double* %".806"
  %".808" = getelementptr inbounds double, double* %"R", i64 1
  store double              0x0, double* %".808"
  %".810" = getelementptr inbounds double, double* %"R", i64 2
  store double %"W_RAnkSag_02", double* %".810"
  %".812" = getelementptr inbounds double, double* %"R", i64 3
  store double              0x0, double* %".812"
  %".814" = getelementptr inbounds double, double* %"R", i64 4
  store double 0x3ff0000000000000, double* %".814"
  %".816" = getelementptr inbounds double, double* %"R", i64 5
  store double              0x0, double* %".816"
  %".818" = getelementptr inbounds double, double* %"R", i64 6
  store double %"W_RAnkSag_20", double* %".818"
  %".820" = getelementptr inbounds double, double* %"R", i64 7
  store double              0x0, double* %".820"
  %".822" = getelementptr inbounds double, double* %"R", i64 8
  store double %"W_RAnkSag_22", double* %".822"
  %".824" = getelementptr inbounds double, double* %"P", i64 3
  store double %"PT_r_ball_x", double* %".824"
  %".826" = getelementptr inbounds double, double* %"P", i64 4
  store double %"P_RKneeSag_y", double* %".826"
  %".828" = getelementptr inbounds double, double* %"P", i64 5
  store double %"PT_r_ball_z", double* %".828"
  %".830" = getelementptr inbounds double, double* %"V", i64 3
  store double %"V_0_2", double* %".830"
  %".832" = getelementptr inbounds double, double* %"V", i64 4
  store double              0x0, double* %".832"
  %".834" = getelementptr inbounds double, double* %"V", i64 5
  store double %"V_2_2", double* %".834"
  %".836" = getelementptr inbounds double, double* %"OM", i64 3
  store double              0x0, double* %".836"
  %".838" = getelementptr inbounds double, double* %"OM", i64 4
  store double %"OM_RAnkSag_y", double* %".838"
  %".840" = getelementptr inbounds double, double* %"OM", i64 5
  store double              0x0, double* %".840"
  %".842" = getelementptr inbounds double, double* %"R", i64 9
  store double %"W_RAnkSag_00", double* %".842"
  %".844" = getelementptr inbounds double, double* %"R", i64 10
  store double              0x0, double* %".844"
  %".846" = getelementptr inbounds double, double* %"R", i64 11
  store double %"W_RAnkSag_02", double* %".846"
  %".848" = getelementptr inbounds double, double* %"R", i64 12
  store double              0x0, double* %".848"
  %".850" = getelementptr inbounds double, double* %"R", i64 13
  store double 0x3ff0000000000000, double* %".850"
  %".852" = getelementptr inbounds double, double* %"R", i64 14
  store double              0x0, double* %".852"
  %".854" = getelementptr inbounds double, double* %"R", i64 15
  store double %"W_RAnkSag_20", double* %".854"
  %".856" = getelementptr inbounds double, double* %"R", i64 16
  store double              0x0, double* %".856"
  %".858" = getelementptr inbounds double, double* %"R", i64 17
  store double %"W_RAnkSag_22", double* %".858"
  %".860" = getelementptr inbounds double, double* %"P", i64 6
  store double %"PT_r_sole_front_left_x", double* %".860"
  %".862" = getelementptr inbounds double, double* %"P", i64 7
  store double %"PT_r_sole_front_left_y", double* %".862"
  %".864" = getelementptr inbounds double, double* %"P", i64 8
  store double %"PT_r_sole_front_left_z", double* %".864"
  %".866" = getelementptr inbounds double, double* %"V", i64 6
  store double %"V_0_3", double* %".866"
  %".868" = getelementptr inbounds double, double* %"V", i64 7
  store double              0x0, double* %".868"
  %".870" = getelementptr inbounds double, double* %"V", i64 8
  store double %"V_2_3", double* %".870"
  %".872" = getelementptr inbounds double, double* %"OM", i64 6
  store double              0x0, double* %".872"
  %".874" = getelementptr inbounds double, double* %"OM", i64 7
  store double %"OM_RAnkSag_y", double* %".874"
  %".876" = getelementptr inbounds double, double* %"OM", i64 8
  store double              0x0, double* %".876"
  %".878" = getelementptr inbounds double, double* %"R", i64 18
  store double %"W_RAnkSag_00", double* %".878"
  %".880" = getelementptr inbounds double, double* %"R", i64 19
  store double              0x0, double* %".880"
  %".882" = getelementptr inbounds double, double* %"R", i64 20
  store double %"W_RAnkSag_02", double* %".882"
  %".884" = getelementptr inbounds double, double* %"R", i64 21
  store double              0x0, double* %".884"
  %".886" = getelementptr inbounds double, double* %"R", i64 22
  store double 0x3ff0000000000000, double* %".886"
  %".888" = getelementptr inbounds double, double* %"R", i64 23
  store double              0x0, double* %".888"
  %".890" = getelementptr inbounds double, double* %"R", i64 24
  store double %"W_RAnkSag_20", double* %".890"
  %".892" = getelementptr inbounds double, double* %"R", i64 25
  store double              0x0, double* %".892"
  %".894" = getelementptr inbounds double, double* %"R", i64 26
  store double %"W_RAnkSag_22", double* %".894"
  %".896" = getelementptr inbounds double, double* %"P", i64 9
  store double %"PT_r_sole_front_right_x", double* %".896"
  %".898" = getelementptr inbounds double, double* %"P", i64 10
  store double %"PT_r_sole_front_right_y", double* %".898"
  %".900" = getelementptr inbounds double, double* %"P", i64 11
  store double %"PT_r_sole_front_right_z", double* %".900"
  %".902" = getelementptr inbounds double, double* %"V", i64 9
  store double %"V_0_4", double* %".902"
  %".904" = getelementptr inbounds double, double* %"V", i64 10
  store double              0x0, double* %".904"
  %".906" = getelementptr inbounds double, double* %"V", i64 11
  store double %"V_2_4", double* %".906"
  %".908" = getelementptr inbounds double, double* %"OM", i64 9
  store double              0x0, double* %".908"
  %".910" = getelementptr inbounds double, double* %"OM", i64 10
  store double %"OM_RAnkSag_y", double* %".910"
  %".912" = getelementptr inbounds double, double* %"OM", i64 11
  store double              0x0, double* %".912"
  %".914" = getelementptr inbounds double, double* %"R", i64 27
  store double %"W_RAnkSag_00", double* %".914"
  %".916" = getelementptr inbounds double, double* %"R", i64 28
  store double              0x0, double* %".916"
  %".918" = getelementptr inbounds double, double* %"R", i64 29
  store double %"W_RAnkSag_02", double* %".918"
  %".920" = getelementptr inbounds double, double* %"R", i64 30
  store double              0x0, double* %".920"
  %".922" = getelementptr inbounds double, double* %"R", i64 31
  store double 0x3ff0000000000000, double* %".922"
  %".924" = getelementptr inbounds double, double* %"R", i64 32
  store double              0x0, double* %".924"
  %".926" = getelementptr inbounds double, double* %"R", i64 33
  store double %"W_RAnkSag_20", double* %".926"
  %".928" = getelementptr inbounds double, double* %"R", i64 34
  store double              0x0, double* %".928"
  %".930" = getelementptr inbounds double, double* %"R", i64 35
  store double %"W_RAnkSag_22", double* %".930"
  %".932" = getelementptr inbounds double, double* %"P", i64 12
  store double %"PT_r_sole_back_left_x", double* %".932"
  %".934" = getelementptr inbounds double, double* %"P", i64 13
  store double %"PT_r_sole_back_left_y", double* %".934"
  %".936" = getelementptr inbounds double, double* %"P", i64 14
  store double %"PT_r_sole_back_left_z", double* %".936"
  %".938" = getelementptr inbounds double, double* %"V", i64 12
  store double %"V_0_5", double* %".938"
  %".940" = getelementptr inbounds double, double* %"V", i64 13
  store double              0x0, double* %".940"
  %".942" = getelementptr inbounds double, double* %"V", i64 14
  store double %"V_2_5", double* %".942"
  %".944" = getelementptr inbounds double, double* %"OM", i64 12
  store double              0x0, double* %".944"
  %".946" = getelementptr inbounds double, double* %"OM", i64 13
  store double %"OM_RAnkSag_y", double* %".946"
  %".948" = getelementptr inbounds double, double* %"OM", i64 14
  store double              0x0, double* %".948"
  %".950" = getelementptr inbounds double, double* %"R", i64 36
  store double %"W_RAnkSag_00", double* %".950"
  %".952" = getelementptr inbounds double, double* %"R", i64 37
  store double              0x0, double* %".952"
  %".954" = getelementptr inbounds double, double* %"R", i64 38
  store double %"W_RAnkSag_02", double* %".954"
  %".956" = getelementptr inbounds double, double* %"R", i64 39
  store double              0x0, double* %".956"
  %".958" = getelementptr inbounds double, double* %"R", i64 40
  store double 0x3ff0000000000000, double* %".958"
  %".960" = getelementptr inbounds double, double* %"R", i64 41
  store double              0x0, double* %".960"
  %".962" = getelementptr inbounds double, double* %"R", i64 42
  store double %"W_RAnkSag_20", double* %".962"
  %".964" = getelementptr inbounds double, double* %"R", i64 43
  store double              0x0, double* %".964"
  %".966" = getelementptr inbounds double, double* %"R", i64 44
  store double %"W_RAnkSag_22", double* %".966"
  %".968" = getelementptr inbounds double, double* %"P", i64 15
  store double %"PT_r_sole_back_right_x", double* %".968"
  %".970" = getelementptr inbounds double, double* %"P", i64 16
  store double %"PT_r_sole_back_right_y", double* %".970"
  %".972" = getelementptr inbounds double, double* %"P", i64 17
  store double %"PT_r_sole_back_right_z", double* %".972"
  %".974" = getelementptr inbounds double, double* %"V", i64 15
  store double %"V_0_6", double* %".974"
  %".976" = getelementptr inbounds double, double* %"V", i64 16
  store double              0x0, double* %".976"
  %".978" = getelementptr inbounds double, double* %"V", i64 17
  store double %"V_2_6", double* %".978"
  %".980" = getelementptr inbounds double, double* %"OM", i64 15
  store double              0x0, double* %".980"
  %".982" = getelementptr inbounds double, double* %"OM", i64 16
  store double %"OM_RAnkSag_y", double* %".982"
  %".984" = getelementptr inbounds double, double* %"OM", i64 17
  store double              0x0, double* %".984"
  %".986" = getelementptr inbounds double, double* %"R", i64 45
  store double %"W_RAnkSag_00", double* %".986"
  %".988" = getelementptr inbounds double, double* %"R", i64 46
  store double              0x0, double* %".988"
  %".990" = getelementptr inbounds double, double* %"R", i64 47
  store double %"W_RAnkSag_02", double* %".990"
  %".992" = getelementptr inbounds double, double* %"R", i64 48
  store double              0x0, double* %".992"
  %".994" = getelementptr inbounds double, double* %"R", i64 49
  store double 0x3ff0000000000000, double* %".994"
  %".996" = getelementptr inbounds double, double* %"R", i64 50
  store double              0x0, double* %".996"
  %".998" = getelementptr inbounds double, double* %"R", i64 51
  store double %"W_RAnkSag_20", double* %".998"
  %".1000" = getelementptr inbounds double, double* %"R", i64 52
  store double              0x0, double* %".1000"
  %".1002" = getelementptr inbounds double, double* %"R", i64 53
  store double %"W_RAnkSag_22", double* %".1002"
  %".1004" = getelementptr inbounds double, double* %"P", i64 18
  store double %"PT_r_sole_x", double* %".1004"
  %".1006" = getelementptr inbounds double, double* %"P", i64 19
  store double %"P_RKneeSag_y", double* %".1006"
  %".1008" = getelementptr inbounds double, double* %"P", i64 20
  store double %"PT_r_sole_z", double* %".1008"
  %".1010" = getelementptr inbounds double, double* %"V", i64 18
  store double %"V_0_7", double* %".1010"
  %".1012" = getelementptr inbounds double, double* %"V", i64 19
  store double              0x0, double* %".1012"
  %".1014" = getelementptr inbounds double, double* %"V", i64 20
  store double %"V_2_7", double* %".1014"
  %".1016" = getelementptr inbounds double, double* %"OM", i64 18
  store double              0x0, double* %".1016"
  %".1018" = getelementptr inbounds double, double* %"OM", i64 19
  store double %"OM_RAnkSag_y", double* %".1018"
  %".1020" = getelementptr inbounds double, double* %"OM", i64 20
  store double              0x0, double* %".1020"
  %".1022" = getelementptr inbounds double, double* %"R", i64 54
  store double %"W_RAnkSag_00", double* %".1022"
  %".1024" = getelementptr inbounds double, double* %"R", i64 55
  store double              0x0, double* %".1024"
  %".1026" = getelementptr inbounds double, double* %"R", i64 56
  store double %"W_RAnkSag_02", double* %".1026"
  %".1028" = getelementptr inbounds double, double* %"R", i64 57
  store double              0x0, double* %".1028"
  %".1030" = getelementptr inbounds double, double* %"R", i64 58
  store double 0x3ff0000000000000, double* %".1030"
  %".1032" = getelementptr inbounds double, double* %"R", i64 59
  store double              0x0, double* %".1032"
  %".1034" = getelementptr inbounds double, double* %"R", i64 60
  store double %"W_RAnkSag_20", double* %".1034"
  %".1036" = getelementptr inbounds double, double* %"R", i64 61
  store double              0x0, double* %".1036"
  %".1038" = getelementptr inbounds double, double* %"R", i64 62
  store double %"W_RAnkSag_22", double* %".1038"
  %".1040" = getelementptr inbounds double, double* %"P", i64 21
  store double %"PT_r_leg_ft_x", double* %".1040"
  %".1042" = getelementptr inbounds double, double* %"P", i64 22
  store double %"P_RKneeSag_y", double* %".1042"
  %".1044" = getelementptr inbounds double, double* %"P", i64 23
  store double %"PT_r_leg_ft_z", double* %".1044"
  %".1046" = getelementptr inbounds double, double* %"V", i64 21
  store double %"V_0_8", double* %".1046"
  %".1048" = getelementptr inbounds double, double* %"V", i64 22
  store double              0x0, double* %".1048"
  %".1050" = getelementptr inbounds double, double* %"V", i64 23
  store double %"V_2_8", double* %".1050"
  %".1052" = getelementptr inbounds double, double* %"OM", i64 21
  store double              0x0, double* %".1052"
  %".1054" = getelementptr inbounds double, double* %"OM", i64 22
  store double %"OM_RAnkSag_y", double* %".1054"
  %".1056" = getelementptr inbounds double, double* %"OM", i64 23
  store double              0x0, double* %".1056"
  %".1058" = getelementptr inbounds double, double* %"R", i64 63
  store double %"W_RAnkSag_00", double* %".1058"
  %".1060" = getelementptr inbounds double, double* %"R", i64 64
  store double              0x0, double* %".1060"
  %".1062" = getelementptr inbounds double, double* %"R", i64 65
  store double %"W_RAnkSag_02", double* %".1062"
  %".1064" = getelementptr inbounds double, double* %"R", i64 66
  store double              0x0, double* %".1064"
  %".1066" = getelementptr inbounds double, double* %"R", i64 67
  store double 0x3ff0000000000000, double* %".1066"
  %".1068" = getelementptr inbounds double, double* %"R", i64 68
  store double              0x0, double* %".1068"
  %".1070" = getelementptr inbounds double, double* %"R", i64 69
  store double %"W_RAnkSag_20", double* %".1070"
  %".1072" = getelementptr inbounds double, double* %"R", i64 70
  store double              0x0, double* %".1072"
  %".1074" = getelementptr inbounds double, double* %"R", i64 71
  store double %"W_RAnkSag_22", double* %".1074"
  %".1076" = getelementptr inbounds double, double* %"P", i64 24
  store double %"P_RAnkSag_x", double* %".1076"
  %".1078" = getelementptr inbounds double, double* %"P", i64 25
  store double %"P_RKneeSag_y", double* %".1078"
  %".1080" = getelementptr inbounds double, double* %"P", i64 26
  store double %"P_RAnkSag_z", double* %".1080"
  %".1082" = getelementptr inbounds double, double* %"V", i64 24
  store double %"V_0_9", double* %".1082"
  %".1084" = getelementptr inbounds double, double* %"V", i64 25
  store double              0x0, double* %".1084"
  %".1086" = getelementptr inbounds double, double* %"V", i64 26
  store double %"V_2_9", double* %".1086"
  %".1088" = getelementptr inbounds double, double* %"OM", i64 24
  store double              0x0, double* %".1088"
  %".1090" = getelementptr inbounds double, double* %"OM", i64 25
  store double %"OM_RAnkSag_y", double* %".1090"
  %".1092" = getelementptr inbounds double, double* %"OM", i64 26
  store double              0x0, double* %".1092"
  %".1094" = getelementptr inbounds double, double* %"R", i64 72
  store double %"W_RAnkSag_00", double* %".1094"
  %".1096" = getelementptr inbounds double, double* %"R", i64 73
  store double              0x0, double* %".1096"
  %".1098" = getelementptr inbounds double, double* %"R", i64 74
  store double %"W_RAnkSag_02", double* %".1098"
  %".1100" = getelementptr inbounds double, double* %"R", i64 75
  store double              0x0, double* %".1100"
  %".1102" = getelementptr inbounds double, double* %"R", i64 76
  store double 0x3ff0000000000000, double* %".1102"
  %".1104" = getelementptr inbounds double, double* %"R", i64 77
  store double              0x0, double* %".1104"
  %".1106" = getelementptr inbounds double, double* %"R", i64 78
  store double %"W_RAnkSag_20", double* %".1106"
  %".1108" = getelementptr inbounds double, double* %"R", i64 79
  store double              0x0, double* %".1108"
  %".1110" = getelementptr inbounds double, double* %"R", i64 80
  store double %"W_RAnkSag_22", double* %".1110"
  %".1112" = getelementptr inbounds double, double* %"P", i64 27
  store double %"PT_l_heel_x", double* %".1112"
  %".1114" = getelementptr inbounds double, double* %"P", i64 28
  store double %"P_LKneeSag_y", double* %".1114"
  %".1116" = getelementptr inbounds double, double* %"P", i64 29
  store double %"PT_l_heel_z", double* %".1116"
  %".1118" = getelementptr inbounds double, double* %"V", i64 27
  store double %"V_0_10", double* %".1118"
  %".1120" = getelementptr inbounds double, double* %"V", i64 28
  store double              0x0, double* %".1120"
  %".1122" = getelementptr inbounds double, double* %"V", i64 29
  store double %"V_2_10", double* %".1122"
  %".1124" = getelementptr inbounds double, double* %"OM", i64 27
  store double              0x0, double* %".1124"
  %".1126" = getelementptr inbounds double, double* %"OM", i64 28
  store double %"OM_LAnkSag_y", double* %".1126"
  %".1128" = getelementptr inbounds double, double* %"OM", i64 29
  store double              0x0, double* %".1128"
  %".1130" = getelementptr inbounds double, double* %"R", i64 81
  store double %"W_LAnkSag_00", double* %".1130"
  %".1132" = getelementptr inbounds double, double* %"R", i64 82
  store double              0x0, double* %".1132"
  %".1134" = getelementptr inbounds double, double* %"R", i64 83
  store double %"W_LAnkSag_02", double* %".1134"
  %".1136" = getelementptr inbounds double, double* %"R", i64 84
  store double              0x0, double* %".1136"
  %".1138" = getelementptr inbounds double, double* %"R", i64 85
  store double 0x3ff0000000000000, double* %".1138"
  %".1140" = getelementptr inbounds double, double* %"R", i64 86
  store double              0x0, double* %".1140"
  %".1142" = getelementptr inbounds double, double* %"R", i64 87
  store double %"W_LAnkSag_20", double* %".1142"
  %".1144" = getelementptr inbounds double, double* %"R", i64 88
  store double              0x0, double* %".1144"
  %".1146" = getelementptr inbounds double, double* %"R", i64 89
  store double %"W_LAnkSag_22", double* %".1146"
  %".1148" = getelementptr inbounds double, double* %"P", i64 30
  store double %"PT_l_ball_x", double* %".1148"
  %".1150" = getelementptr inbounds double, double* %"P", i64 31
  store double %"P_LKneeSag_y", double* %".1150"
  %".1152" = getelementptr inbounds double, double* %"P", i64 32
  store double %"PT_l_ball_z", double* %".1152"
  %".1154" = getelementptr inbounds double, double* %"V", i64 30
  store double %"V_0_11", double* %".1154"
  %".1156" = getelementptr inbounds double, double* %"V", i64 31
  store double              0x0, double* %".1156"
  %".1158" = getelementptr inbounds double, double* %"V", i64 32
  store double %"V_2_11", double* %".1158"
  %".1160" = getelementptr inbounds double, double* %"OM", i64 30
  store double              0x0, double* %".1160"
  %".1162" = getelementptr inbounds double, double* %"OM", i64 31
  store double %"OM_LAnkSag_y", double* %".1162"
  %".1164" = getelementptr inbounds double, double* %"OM", i64 32
  store double              0x0, double* %".1164"
  %".1166" = getelementptr inbounds double, double* %"R", i64 90
  store double %"W_LAnkSag_00", double* %".1166"
  %".1168" = getelementptr inbounds double, double* %"R", i64 91
  store double              0x0, double* %".1168"
  %".1170" = getelementptr inbounds double, double* %"R", i64 92
  store double %"W_LAnkSag_02", double* %".1170"
  %".1172" = getelementptr inbounds double, double* %"R", i64 93
  store double              0x0, double* %".1172"
  %".1174" = getelementptr inbounds double, double* %"R", i64 94
  store double 0x3ff0000000000000, double* %".1174"
  %".1176" = getelementptr inbounds double, double* %"R", i64 95
  store double              0x0, double* %".1176"
  %".1178" = getelementptr inbounds double, double* %"R", i64 96
  store double %"W_LAnkSag_20", double* %".1178"
  %".1180" = getelementptr inbounds double, double* %"R", i64 97
  store double              0x0, double* %".1180"
  %".1182" = getelementptr inbounds double, double* %"R", i64 98
  store double %"W_LAnkSag_22", double* %".1182"
  %".1184" = getelementptr inbounds double, double* %"P", i64 33
  store double %"PT_l_sole_front_left_x", double* %".1184"
  %".1186" = getelementptr inbounds double, double* %"P", i64 34
  store double %"PT_l_sole_front_left_y", double* %".1186"
  %".1188" = getelementptr inbounds double, double* %"P", i64 35
  store double %"PT_l_sole_front_left_z", double* %".1188"
  %".1190" = getelementptr inbounds double, double* %"V", i64 33
  store double %"V_0_12", double* %".1190"
  %".1192" = getelementptr inbounds double, double* %"V", i64 34
  store double              0x0, double* %".1192"
  %".1194" = getelementptr inbounds double, double* %"V", i64 35
  store double %"V_2_12", double* %".1194"
  %".1196" = getelementptr inbounds double, double* %"OM", i64 33
  store double              0x0, double* %".1196"
  %".1198" = getelementptr inbounds double, double* %"OM", i64 34
  store double %"OM_LAnkSag_y", double* %".1198"
  %".1200" = getelementptr inbounds double, double* %"OM", i64 35
  store double              0x0, double* %".1200"
  %".1202" = getelementptr inbounds double, double* %"R", i64 99
  store double %"W_LAnkSag_00", double* %".1202"
  %".1204" = getelementptr inbounds double, double* %"R", i64 100
  store double              0x0, double* %".1204"
  %".1206" = getelementptr inbounds double, double* %"R", i64 101
  store double %"W_LAnkSag_02", double* %".1206"
  %".1208" = getelementptr inbounds double, double* %"R", i64 102
  store double              0x0, double* %".1208"
  %".1210" = getelementptr inbounds double, double* %"R", i64 103
  store double 0x3ff0000000000000, double* %".1210"
  %".1212" = getelementptr inbounds double, double* %"R", i64 104
  store double              0x0, double* %".1212"
  %".1214" = getelementptr inbounds double, double* %"R", i64 105
  store double %"W_LAnkSag_20", double* %".1214"
  %".1216" = getelementptr inbounds double, double* %"R", i64 106
  store double              0x0, double* %".1216"
  %".1218" = getelementptr inbounds double, double* %"R", i64 107
  store double %"W_LAnkSag_22", double* %".1218"
  %".1220" = getelementptr inbounds double, double* %"P", i64 36
  store double %"PT_l_sole_front_right_x", double* %".1220"
  %".1222" = getelementptr inbounds double, double* %"P", i64 37
  store double %"PT_l_sole_front_right_y", double* %".1222"
  %".1224" = getelementptr inbounds double, double* %"P", i64 38
  store double %"PT_l_sole_front_right_z", double* %".1224"
  %".1226" = getelementptr inbounds double, double* %"V", i64 36
  store double %"V_0_13", double* %".1226"
  %".1228" = getelementptr inbounds double, double* %"V", i64 37
  store double              0x0, double* %".1228"
  %".1230" = getelementptr inbounds double, double* %"V", i64 38
  store double %"V_2_13", double* %".1230"
  %".1232" = getelementptr inbounds double, double* %"OM", i64 36
  store double              0x0, double* %".1232"
  %".1234" = getelementptr inbounds double, double* %"OM", i64 37
  store double %"OM_LAnkSag_y", double* %".1234"
  %".1236" = getelementptr inbounds double, double* %"OM", i64 38
  store double              0x0, double* %".1236"
  %".1238" = getelementptr inbounds double, double* %"R", i64 108
  store double %"W_LAnkSag_00", double* %".1238"
  %".1240" = getelementptr inbounds double, double* %"R", i64 109
  store double              0x0, double* %".1240"
  %".1242" = getelementptr inbounds double, double* %"R", i64 110
  store double %"W_LAnkSag_02", double* %".1242"
  %".1244" = getelementptr inbounds double, double* %"R", i64 111
  store double              0x0, double* %".1244"
  %".1246" = getelementptr inbounds double, double* %"R", i64 112
  store double 0x3ff0000000000000, double* %".1246"
  %".1248" = getelementptr inbounds double, double* %"R", i64 113
  store double              0x0, double* %".1248"
  %".1250" = getelementptr inbounds double, double* %"R", i64 114
  store double %"W_LAnkSag_20", double* %".1250"
  %".1252" = getelementptr inbounds double, double* %"R", i64 115
  store double              0x0, double* %".1252"
  %".1254" = getelementptr inbounds double, double* %"R", i64 116
  store double %"W_LAnkSag_22", double* %".1254"
  %".1256" = getelementptr inbounds double, double* %"P", i64 39
  store double %"PT_l_sole_back_left_x", double* %".1256"
  %".1258" = getelementptr inbounds double, double* %"P", i64 40
  store double %"PT_l_sole_back_left_y", double* %".1258"
  %".1260" = getelementptr inbounds double, double* %"P", i64 41
  store double %"PT_l_sole_back_left_z", double* %".1260"
  %".1262" = getelementptr inbounds double, double* %"V", i64 39
  store double %"V_0_14", double* %".1262"
  %".1264" = getelementptr inbounds double, double* %"V", i64 40
  store double              0x0, double* %".1264"
  %".1266" = getelementptr inbounds double, double* %"V", i64 41
  store double %"V_2_14", double* %".1266"
  %".1268" = getelementptr inbounds double, double* %"OM", i64 39
  store double              0x0, double* %".1268"
  %".1270" = getelementptr inbounds double, double* %"OM", i64 40
  store double %"OM_LAnkSag_y", double* %".1270"
  %".1272" = getelementptr inbounds double, double* %"OM", i64 41
  store double              0x0, double* %".1272"
  %".1274" = getelementptr inbounds double, double* %"R", i64 117
  store double %"W_LAnkSag_00", double* %".1274"
  %".1276" = getelementptr inbounds double, double* %"R", i64 118
  store double              0x0, double* %".1276"
  %".1278" = getelementptr inbounds double, double* %"R", i64 119
  store double %"W_LAnkSag_02", double* %".1278"
  %".1280" = getelementptr inbounds double, double* %"R", i64 120
  store double              0x0, double* %".1280"
  %".1282" = getelementptr inbounds double, double* %"R", i64 121
  store double 0x3ff0000000000000, double* %".1282"
  %".1284" = getelementptr inbounds double, double* %"R", i64 122
  store double              0x0, double* %".1284"
  %".1286" = getelementptr inbounds double, double* %"R", i64 123
  store double %"W_LAnkSag_20", double* %".1286"
  %".1288" = getelementptr inbounds double, double* %"R", i64 124
  store double              0x0, double* %".1288"
  %".1290" = getelementptr inbounds double, double* %"R", i64 125
  store double %"W_LAnkSag_22", double* %".1290"
  %".1292" = getelementptr inbounds double, double* %"P", i64 42
  store double %"PT_l_sole_back_right_x", double* %".1292"
  %".1294" = getelementptr inbounds double, double* %"P", i64 43
  store double %"PT_l_sole_back_right_y", double* %".1294"
  %".1296" = getelementptr inbounds double, double* %"P", i64 44
  store double %"PT_l_sole_back_right_z", double* %".1296"
  %".1298" = getelementptr inbounds double, double* %"V", i64 42
  store double %"V_0_15", double* %".1298"
  %".1300" = getelementptr inbounds double, double* %"V", i64 43
  store double              0x0, double* %".1300"
  %".1302" = getelementptr inbounds double, double* %"V", i64 44
  store double %"V_2_15", double* %".1302"
  %".1304" = getelementptr inbounds double, double* %"OM", i64 42
  store double              0x0, double* %".1304"
  %".1306" = getelementptr inbounds double, double* %"OM", i64 43
  store double %"OM_LAnkSag_y", double* %".1306"
  %".1308" = getelementptr inbounds double, double* %"OM", i64 44
  store double              0x0, double* %".1308"
  %".1310" = getelementptr inbounds double, double* %"R", i64 126
  store double %"W_LAnkSag_00", double* %".1310"
  %".1312" = getelementptr inbounds double, double* %"R", i64 127
  store double              0x0, double* %".1312"
  %".1314" = getelementptr inbounds double, double* %"R", i64 128
  store double %"W_LAnkSag_02", double* %".1314"
  %".1316" = getelementptr inbounds double, double* %"R", i64 129
  store double              0x0, double* %".1316"
  %".1318" = getelementptr inbounds double, double* %"R", i64 130
  store double 0x3ff0000000000000, double* %".1318"
  %".1320" = getelementptr inbounds double, double* %"R", i64 131
  store double              0x0, double* %".1320"
  %".1322" = getelementptr inbounds double, double* %"R", i64 132
  store double %"W_LAnkSag_20", double* %".1322"
  %".1324" = getelementptr inbounds double, double* %"R", i64 133
  store double              0x0, double* %".1324"
  %".1326" = getelementptr inbounds double, double* %"R", i64 134
  store double %"W_LAnkSag_22", double* %".1326"
  %".1328" = getelementptr inbounds double, double* %"P", i64 45
  store double %"PT_l_sole_x", double* %".1328"
  %".1330" = getelementptr inbounds double, double* %"P", i64 46
  store double %"P_LKneeSag_y", double* %".1330"
  %".1332" = getelementptr inbounds double, double* %"P", i64 47
  store double %"PT_l_sole_z", double* %".1332"
  %".1334" = getelementptr inbounds double, double* %"V", i64 45
  store double %"V_0_16", double* %".1334"
  %".1336" = getelementptr inbounds double, double* %"V", i64 46
  store double              0x0, double* %".1336"
  %".1338" = getelementptr inbounds double, double* %"V", i64 47
  store double %"V_2_16", double* %".1338"
  %".1340" = getelementptr inbounds double, double* %"OM", i64 45
  store double              0x0, double* %".1340"
  %".1342" = getelementptr inbounds double, double* %"OM", i64 46
  store double %"OM_LAnkSag_y", double* %".1342"
  %".1344" = getelementptr inbounds double, double* %"OM", i64 47
  store double              0x0, double* %".1344"
  %".1346" = getelementptr inbounds double, double* %"R", i64 135
  store double %"W_LAnkSag_00", double* %".1346"
  %".1348" = getelementptr inbounds double, double* %"R", i64 136
  store double              0x0, double* %".1348"
  %".1350" = getelementptr inbounds double, double* %"R", i64 137
  store double %"W_LAnkSag_02", double* %".1350"
  %".1352" = getelementptr inbounds double, double* %"R", i64 138
  store double              0x0, double* %".1352"
  %".1354" = getelementptr inbounds double, double* %"R", i64 139
  store double 0x3ff0000000000000, double* %".1354"
  %".1356" = getelementptr inbounds double, double* %"R", i64 140
  store double              0x0, double* %".1356"
  %".1358" = getelementptr inbounds double, double* %"R", i64 141
  store double %"W_LAnkSag_20", double* %".1358"
  %".1360" = getelementptr inbounds double, double* %"R", i64 142
  store double              0x0, double* %".1360"
  %".1362" = getelementptr inbounds double, double* %"R", i64 143
  store double %"W_LAnkSag_22", double* %".1362"
  %".1364" = getelementptr inbounds double, double* %"P", i64 48
  store double %"PT_l_leg_ft_x", double* %".1364"
  %".1366" = getelementptr inbounds double, double* %"P", i64 49
  store double %"P_LKneeSag_y", double* %".1366"
  %".1368" = getelementptr inbounds double, double* %"P", i64 50
  store double %"PT_l_leg_ft_z", double* %".1368"
  %".1370" = getelementptr inbounds double, double* %"V", i64 48
  store double %"V_0_17", double* %".1370"
  %".1372" = getelementptr inbounds double, double* %"V", i64 49
  store double              0x0, double* %".1372"
  %".1374" = getelementptr inbounds double, double* %"V", i64 50
  store double %"V_2_17", double* %".1374"
  %".1376" = getelementptr inbounds double, double* %"OM", i64 48
  store double              0x0, double* %".1376"
  %".1378" = getelementptr inbounds double, double* %"OM", i64 49
  store double %"OM_LAnkSag_y", double* %".1378"
  %".1380" = getelementptr inbounds double, double* %"OM", i64 50
  store double              0x0, double* %".1380"
  %".1382" = getelementptr inbounds double, double* %"R", i64 144
  store double %"W_LAnkSag_00", double* %".1382"
  %".1384" = getelementptr inbounds double, double* %"R", i64 145
  store double              0x0, double* %".1384"
  %".1386" = getelementptr inbounds double, double* %"R", i64 146
  store double %"W_LAnkSag_02", double* %".1386"
  %".1388" = getelementptr inbounds double, double* %"R", i64 147
  store double              0x0, double* %".1388"
  %".1390" = getelementptr inbounds double, double* %"R", i64 148
  store double 0x3ff0000000000000, double* %".1390"
  %".1392" = getelementptr inbounds double, double* %"R", i64 149
  store double              0x0, double* %".1392"
  %".1394" = getelementptr inbounds double, double* %"R", i64 150
  store double %"W_LAnkSag_20", double* %".1394"
  %".1396" = getelementptr inbounds double, double* %"R", i64 151
  store double              0x0, double* %".1396"
  %".1398" = getelementptr inbounds double, double* %"R", i64 152
  store double %"W_LAnkSag_22", double* %".1398"
  %".1400" = getelementptr inbounds double, double* %"P", i64 51
  store double %"P_LAnkSag_x", double* %".1400"
  %".1402" = getelementptr inbounds double, double* %"P", i64 52
  store double %"P_LKneeSag_y", double* %".1402"
  %".1404" = getelementptr inbounds double, double* %"P", i64 53
  store double %"P_LAnkSag_z", double* %".1404"
  %".1406" = getelementptr inbounds double, double* %"V", i64 51
  store double %"V_0_18", double* %".1406"
  %".1408" = getelementptr inbounds double, double* %"V", i64 52
  store double              0x0, double* %".1408"
  %".1410" = getelementptr inbounds double, double* %"V", i64 53
  store double %"V_2_18", double* %".1410"
  %".1412" = getelementptr inbounds double, double* %"OM", i64 51
  store double              0x0, double* %".1412"
  %".1414" = getelementptr inbounds double, double* %"OM", i64 52
  store double %"OM_LAnkSag_y", double* %".1414"
  %".1416" = getelementptr inbounds double, double* %"OM", i64 53
  store double              0x0, double* %".1416"
  %".1418" = getelementptr inbounds double, double* %"R", i64 153
  store double %"W_LAnkSag_00", double* %".1418"
  %".1420" = getelementptr inbounds double, double* %"R", i64 154
  store double              0x0, double* %".1420"
  %".1422" = getelementptr inbounds double, double* %"R", i64 155
  store double %"W_LAnkSag_02", double* %".1422"
  %".1424" = getelementptr inbounds double, double* %"R", i64 156
  store double              0x0, double* %".1424"
  %".1426" = getelementptr inbounds double, double* %"R", i64 157
  store double 0x3ff0000000000000, double* %".1426"
  %".1428" = getelementptr inbounds double, double* %"R", i64 158
  store double              0x0, double* %".1428"
  %".1430" = getelementptr inbounds double, double* %"R", i64 159
  store double %"W_LAnkSag_20", double* %".1430"
  %".1432" = getelementptr inbounds double, double* %"R", i64 160
  store double              0x0, double* %".1432"
  %".1434" = getelementptr inbounds double, double* %"R", i64 161
  store double %"W_LAnkSag_22", double* %".1434"
  %".1436" = getelementptr inbounds double, double* %"P", i64 54
  store double %"q_FB_T1", double* %".1436"
  %".1438" = getelementptr inbounds double, double* %"P", i64 55
  store double %"PT_r_hip_y", double* %".1438"
  %".1440" = getelementptr inbounds double, double* %"P", i64 56
  store double %"q_FB_T3", double* %".1440"
  %".1442" = getelementptr inbounds double, double* %"V", i64 54
  store double %"V_0_19", double* %".1442"
  %".1444" = getelementptr inbounds double, double* %"V", i64 55
  store double              0x0, double* %".1444"
  %".1446" = getelementptr inbounds double, double* %"V", i64 56
  store double %"V_2_19", double* %".1446"
  %".1448" = getelementptr inbounds double, double* %"OM", i64 54
  store double              0x0, double* %".1448"
  %".1450" = getelementptr inbounds double, double* %"OM", i64 55
  store double %"OM_RHipSag_y", double* %".1450"
  %".1452" = getelementptr inbounds double, double* %"OM", i64 56
  store double              0x0, double* %".1452"
  %".1454" = getelementptr inbounds double, double* %"R", i64 162
  store double %"W_RHipSag_00", double* %".1454"
  %".1456" = getelementptr inbounds double, double* %"R", i64 163
  store double              0x0, double* %".1456"
  %".1458" = getelementptr inbounds double, double* %"R", i64 164
  store double %"W_RHipSag_02", double* %".1458"
  %".1460" = getelementptr inbounds double, double* %"R", i64 165
  store double              0x0, double* %".1460"
  %".1462" = getelementptr inbounds double, double* %"R", i64 166
  store double 0x3ff0000000000000, double* %".1462"
  %".1464" = getelementptr inbounds double, double* %"R", i64 167
  store double              0x0, double* %".1464"
  %".1466" = getelementptr inbounds double, double* %"R", i64 168
  store double %"W_RHipSag_20", double* %".1466"
  %".1468" = getelementptr inbounds double, double* %"R", i64 169
  store double              0x0, double* %".1468"
  %".1470" = getelementptr inbounds double, double* %"R", i64 170
  store double %"W_RHipSag_22", double* %".1470"
  %".1472" = getelementptr inbounds double, double* %"P", i64 57
  store double %"q_FB_T1", double* %".1472"
  %".1474" = getelementptr inbounds double, double* %"P", i64 58
  store double %"PT_l_hip_y", double* %".1474"
  %".1476" = getelementptr inbounds double, double* %"P", i64 59
  store double %"q_FB_T3", double* %".1476"
  %".1478" = getelementptr inbounds double, double* %"V", i64 57
  store double %"V_0_20", double* %".1478"
  %".1480" = getelementptr inbounds double, double* %"V", i64 58
  store double              0x0, double* %".1480"
  %".1482" = getelementptr inbounds double, double* %"V", i64 59
  store double %"V_2_20", double* %".1482"
  %".1484" = getelementptr inbounds double, double* %"OM", i64 57
  store double              0x0, double* %".1484"
  %".1486" = getelementptr inbounds double, double* %"OM", i64 58
  store double %"OM_LHipSag_y", double* %".1486"
  %".1488" = getelementptr inbounds double, double* %"OM", i64 59
  store double              0x0, double* %".1488"
  %".1490" = getelementptr inbounds double, double* %"R", i64 171
  store double %"W_LHipSag_00", double* %".1490"
  %".1492" = getelementptr inbounds double, double* %"R", i64 172
  store double              0x0, double* %".1492"
  %".1494" = getelementptr inbounds double, double* %"R", i64 173
  store double %"W_LHipSag_02", double* %".1494"
  %".1496" = getelementptr inbounds double, double* %"R", i64 174
  store double              0x0, double* %".1496"
  %".1498" = getelementptr inbounds double, double* %"R", i64 175
  store double 0x3ff0000000000000, double* %".1498"
  %".1500" = getelementptr inbounds double, double* %"R", i64 176
  store double              0x0, double* %".1500"
  %".1502" = getelementptr inbounds double, double* %"R", i64 177
  store double %"W_LHipSag_20", double* %".1502"
  %".1504" = getelementptr inbounds double, double* %"R", i64 178
  store double              0x0, double* %".1504"
  %".1506" = getelementptr inbounds double, double* %"R", i64 179
  store double %"W_LHipSag_22", double* %".1506"
  %".1508" = getelementptr inbounds double, double* %"P", i64 60
  store double %"q_FB_T1", double* %".1508"
  %".1510" = getelementptr inbounds double, double* %"P", i64 61
  store double              0x0, double* %".1510"
  %".1512" = getelementptr inbounds double, double* %"P", i64 62
  store double %"q_FB_T3", double* %".1512"
  %".1514" = getelementptr inbounds double, double* %"V", i64 60
  store double %"V_0_21", double* %".1514"
  %".1516" = getelementptr inbounds double, double* %"V", i64 61
  store double              0x0, double* %".1516"
  %".1518" = getelementptr inbounds double, double* %"V", i64 62
  store double %"V_2_21", double* %".1518"
  %".1520" = getelementptr inbounds double, double* %"OM", i64 60
  store double              0x0, double* %".1520"
  %".1522" = getelementptr inbounds double, double* %"OM", i64 61
  store double %"qd_FB_R2", double* %".1522"
  %".1524" = getelementptr inbounds double, double* %"OM", i64 62
  store double              0x0, double* %".1524"
  %".1526" = getelementptr inbounds double, double* %"R", i64 180
  store double %"C_FB_R2", double* %".1526"
  %".1528" = getelementptr inbounds double, double* %"R", i64 181
  store double              0x0, double* %".1528"
  %".1530" = getelementptr inbounds double, double* %"R", i64 182
  store double %"S_FB_R2", double* %".1530"
  %".1532" = getelementptr inbounds double, double* %"R", i64 183
  store double              0x0, double* %".1532"
  %".1534" = getelementptr inbounds double, double* %"R", i64 184
  store double 0x3ff0000000000000, double* %".1534"
  %".1536" = getelementptr inbounds double, double* %"R", i64 185
  store double              0x0, double* %".1536"
  %".1538" = getelementptr inbounds double, double* %"R", i64 186
  store double %".775", double* %".1538"
  %".1540" = getelementptr inbounds double, double* %"R", i64 187
  store double              0x0, double* %".1540"
  %".1542" = getelementptr inbounds double, double* %"R", i64 188
  store double %"C_FB_R2", double* %".1542"
  %".1544" = getelementptr inbounds double, double* %"P", i64 63
  store double %"PT_imu_x", double* %".1544"
  %".1546" = getelementptr inbounds double, double* %"P", i64 64
  store double %"d_imu_link_y", double* %".1546"
  %".1548" = getelementptr inbounds double, double* %"P", i64 65
  store double %"PT_imu_z", double* %".1548"
  %".1550" = getelementptr inbounds double, double* %"V", i64 63
  store double %"V_0_22", double* %".1550"
  %".1552" = getelementptr inbounds double, double* %"V", i64 64
  store double              0x0, double* %".1552"
  %".1554" = getelementptr inbounds double, double* %"V", i64 65
  store double %"V_2_22", double* %".1554"
  %".1556" = getelementptr inbounds double, double* %"OM", i64 63
  store double              0x0, double* %".1556"
  %".1558" = getelementptr inbounds double, double* %"OM", i64 64
  store double %"qd_FB_R2", double* %".1558"
  %".1560" = getelementptr inbounds double, double* %"OM", i64 65
  store double              0x0, double* %".1560"
  %".1562" = getelementptr inbounds double, double* %"R", i64 189
  store double              0x0, double* %".1562"
  %".1564" = getelementptr inbounds double, double* %"R", i64 190
  store double %"S_FB_R2", double* %".1564"
  %".1566" = getelementptr inbounds double, double* %"R", i64 191
  store double %"C_FB_R2", double* %".1566"
  %".1568" = getelementptr inbounds double, double* %"R", i64 192
  store double 0x3ff0000000000000, double* %".1568"
  %".1570" = getelementptr inbounds double, double* %"R", i64 193
  store double              0x0, double* %".1570"
  %".1572" = getelementptr inbounds double, double* %"R", i64 194
  store double              0x0, double* %".1572"
  %".1574" = getelementptr inbounds double, double* %"R", i64 195
  store double              0x0, double* %".1574"
  %".1576" = getelementptr inbounds double, double* %"R", i64 196
  store double %"C_FB_R2", double* %".1576"
  %".1578" = getelementptr inbounds double, double* %"R", i64 197
  store double %".778", double* %".1578"
  %".1580" = getelementptr inbounds double, double* %"P", i64 66
  store double %"PT_trunk_com_x", double* %".1580"
  %".1582" = getelementptr inbounds double, double* %"P", i64 67
  store double %"dpt_trunk_com_y", double* %".1582"
  %".1584" = getelementptr inbounds double, double* %"P", i64 68
  store double %"PT_trunk_com_z", double* %".1584"
  %".1586" = getelementptr inbounds double, double* %"V", i64 66
  store double %"V_0_23", double* %".1586"
  %".1588" = getelementptr inbounds double, double* %"V", i64 67
  store double              0x0, double* %".1588"
  %".1590" = getelementptr inbounds double, double* %"V", i64 68
  store double %"V_2_23", double* %".1590"
  %".1592" = getelementptr inbounds double, double* %"OM", i64 66
  store double              0x0, double* %".1592"
  %".1594" = getelementptr inbounds double, double* %"OM", i64 67
  store double %"qd_FB_R2", double* %".1594"
  %".1596" = getelementptr inbounds double, double* %"OM", i64 68
  store double              0x0, double* %".1596"
  %".1598" = getelementptr inbounds double, double* %"R", i64 198
  store double %"C_FB_R2", double* %".1598"
  %".1600" = getelementptr inbounds double, double* %"R", i64 199
  store double              0x0, double* %".1600"
  %".1602" = getelementptr inbounds double, double* %"R", i64 200
  store double %"S_FB_R2", double* %".1602"
  %".1604" = getelementptr inbounds double, double* %"R", i64 201
  store double              0x0, double* %".1604"
  %".1606" = getelementptr inbounds double, double* %"R", i64 202
  store double 0x3ff0000000000000, double* %".1606"
  %".1608" = getelementptr inbounds double, double* %"R", i64 203
  store double              0x0, double* %".1608"
  %".1610" = getelementptr inbounds double, double* %"R", i64 204
  store double %".781", double* %".1610"
  %".1612" = getelementptr inbounds double, double* %"R", i64 205
  store double              0x0, double* %".1612"
  %".1614" = getelementptr inbounds double, double* %"R", i64 206
  store double %"C_FB_R2", double* %".1614"
  %".1616" = getelementptr inbounds double, double* %"P", i64 69
  store double %"PT_r_neck_x", double* %".1616"
  %".1618" = getelementptr inbounds double, double* %"P", i64 70
  store double %"dpt_r_neck_y", double* %".1618"
  %".1620" = getelementptr inbounds double, double* %"P", i64 71
  store double %"PT_r_neck_z", double* %".1620"
  %".1622" = getelementptr inbounds double, double* %"V", i64 69
  store double %"V_0_24", double* %".1622"
  %".1624" = getelementptr inbounds double, double* %"V", i64 70
  store double              0x0, double* %".1624"
  %".1626" = getelementptr inbounds double, double* %"V", i64 71
  store double %"V_2_24", double* %".1626"
  %".1628" = getelementptr inbounds double, double* %"OM", i64 69
  store double              0x0, double* %".1628"
  %".1630" = getelementptr inbounds double, double* %"OM", i64 70
  store double %"qd_FB_R2", double* %".1630"
  %".1632" = getelementptr inbounds double, double* %"OM", i64 71
  store double              0x0, double* %".1632"
  %".1634" = getelementptr inbounds double, double* %"R", i64 207
  store double %"C_FB_R2", double* %".1634"
  %".1636" = getelementptr inbounds double, double* %"R", i64 208
  store double              0x0, double* %".1636"
  %".1638" = getelementptr inbounds double, double* %"R", i64 209
  store double %"S_FB_R2", double* %".1638"
  %".1640" = getelementptr inbounds double, double* %"R", i64 210
  store double              0x0, double* %".1640"
  %".1642" = getelementptr inbounds double, double* %"R", i64 211
  store double 0x3ff0000000000000, double* %".1642"
  %".1644" = getelementptr inbounds double, double* %"R", i64 212
  store double              0x0, double* %".1644"
  %".1646" = getelementptr inbounds double, double* %"R", i64 213
  store double %".784", double* %".1646"
  %".1648" = getelementptr inbounds double, double* %"R", i64 214
  store double              0x0, double* %".1648"
  %".1650" = getelementptr inbounds double, double* %"R", i64 215
  store double %"C_FB_R2", double* %".1650"
  %".1652" = getelementptr inbounds double, double* %"P", i64 72
  store double %"PT_l_neck_x", double* %".1652"
  %".1654" = getelementptr inbounds double, double* %"P", i64 73
  store double %"dpt_l_neck_y", double* %".1654"
  %".1656" = getelementptr inbounds double, double* %"P", i64 74
  store double %"PT_l_neck_z", double* %".1656"
  %".1658" = getelementptr inbounds double, double* %"V", i64 72
  store double %"V_0_25", double* %".1658"
  %".1660" = getelementptr inbounds double, double* %"V", i64 73
  store double              0x0, double* %".1660"
  %".1662" = getelementptr inbounds double, double* %"V", i64 74
  store double %"V_2_25", double* %".1662"
  %".1664" = getelementptr inbounds double, double* %"OM", i64 72
  store double              0x0, double* %".1664"
  %".1666" = getelementptr inbounds double, double* %"OM", i64 73
  store double %"qd_FB_R2", double* %".1666"
  %".1668" = getelementptr inbounds double, double* %"OM", i64 74
  store double              0x0, double* %".1668"
  %".1670" = getelementptr inbounds double, double* %"R", i64 216
  store double %"C_FB_R2", double* %".1670"
  %".1672" = getelementptr inbounds double, double* %"R", i64 217
  store double              0x0, double* %".1672"
  %".1674" = getelementptr inbounds double, double* %"R", i64 218
  store double %"S_FB_R2", double* %".1674"
  %".1676" = getelementptr inbounds double, double* %"R", i64 219
  store double              0x0, double* %".1676"
  %".1678" = getelementptr inbounds double, double* %"R", i64 220
  store double 0x3ff0000000000000, double* %".1678"
  %".1680" = getelementptr inbounds double, double* %"R", i64 221
  store double              0x0, double* %".1680"
  %".1682" = getelementptr inbounds double, double* %"R", i64 222
  store double %".787", double* %".1682"
  %".1684" = getelementptr inbounds double, double* %"R", i64 223
  store double              0x0, double* %".1684"
  %".1686" = getelementptr inbounds double, double* %"R", i64 224
  store double %"C_FB_R2", double* %".1686"
  ret void
}
