; ModuleID = "mbs_coman_skywalker_point_kinematics_1dbd608aa36af9a5"
target triple = "unknown-unknown-unknown"
target datalayout = ""

define void @"mbs_coman_skywalker_point_kinematics_1dbd608aa36af9a5"(double* noalias %"q", double* noalias %"trig", double* noalias %"qd", double* noalias %"params", double* noalias %"P", double* noalias %"R", double* noalias %"V", double* noalias %"OM") noinline nounwind
{
entry:
  %".10" = getelementptr inbounds double, double* %"trig", i64 16
  %"C_FB_R2" = load double, double* %".10"
  %".12" = getelementptr inbounds double, double* %"trig", i64 17
  %"C_FB_R3" = load double, double* %".12"
  %"W_FB_R3_00" = fmul double %"C_FB_R2", %"C_FB_R3"
  %".15" = getelementptr inbounds double, double* %"trig", i64 18
  %"C_RHipSag" = load double, double* %".15"
  %".17" = fmul double %"C_RHipSag", %"W_FB_R3_00"
  %".18" = getelementptr inbounds double, double* %"trig", i64 4
  %"S_FB_R2" = load double, double* %".18"
  %".20" = getelementptr inbounds double, double* %"trig", i64 6
  %"S_RHipSag" = load double, double* %".20"
  %".22" = fmul double %"S_FB_R2", %"S_RHipSag"
  %"W_RHipSag_00" = fsub double %".17", %".22"
  %".24" = fmul double %"C_RHipSag", %"S_FB_R2"
  %".25" = fmul double %"S_RHipSag", %"W_FB_R3_00"
  %"W_RHipSag_02" = fadd double %".24", %".25"
  %".27" = getelementptr inbounds double, double* %"trig", i64 19
  %"C_RKneeSag" = load double, double* %".27"
  %".29" = fmul double %"C_RKneeSag", %"W_RHipSag_00"
  %".30" = getelementptr inbounds double, double* %"trig", i64 7
  %"S_RKneeSag" = load double, double* %".30"
  %".32" = fmul double %"S_RKneeSag", %"W_RHipSag_02"
  %"W_RKneeSag_00" = fsub double %".29", %".32"
  %".34" = fmul double %"C_RKneeSag", %"W_RHipSag_02"
  %".35" = fmul double %"S_RKneeSag", %"W_RHipSag_00"
  %"W_RKneeSag_02" = fadd double %".34", %".35"
  %".37" = getelementptr inbounds double, double* %"trig", i64 20
  %"C_RAnkSag" = load double, double* %".37"
  %".39" = fmul double %"C_RAnkSag", %"W_RKneeSag_00"
  %".40" = getelementptr inbounds double, double* %"trig", i64 8
  %"S_RAnkSag" = load double, double* %".40"
  %".42" = fmul double %"S_RAnkSag", %"W_RKneeSag_02"
  %"W_RAnkSag_00" = fsub double %".39", %".42"
  %".44" = fmul double %"C_RAnkSag", %"W_RKneeSag_02"
  %".45" = fmul double %"S_RAnkSag", %"W_RKneeSag_00"
  %"W_RAnkSag_02" = fadd double %".44", %".45"
  %".47" = fsub double 0x8000000000000000, %"C_FB_R2"
  %".48" = getelementptr inbounds double, double* %"trig", i64 5
  %"S_FB_R3" = load double, double* %".48"
  %"W_FB_R3_01" = fmul double %".47", %"S_FB_R3"
  %".51" = getelementptr inbounds double, double* %"q", i64 0
  %"q_FB_T1" = load double, double* %".51"
  %".53" = getelementptr inbounds double, double* %"params", i64 14
  %"d_RHipMot_y" = load double, double* %".53"
  %".55" = fmul double %"W_FB_R3_01", %"d_RHipMot_y"
  %"P_RHipSag_x" = fadd double %"q_FB_T1", %".55"
  %".57" = getelementptr inbounds double, double* %"params", i64 27
  %"d_RThighUpLeg_y" = load double, double* %".57"
  %".59" = fmul double %"W_FB_R3_01", %"d_RThighUpLeg_y"
  %".60" = fadd double %"P_RHipSag_x", %".59"
  %".61" = getelementptr inbounds double, double* %"params", i64 54
  %"d_RLowLeg_z" = load double, double* %".61"
  %".63" = getelementptr inbounds double, double* %"params", i64 41
  %"d_RThighLowLeg_z" = load double, double* %".63"
  %".65" = fadd double %"d_RLowLeg_z", %"d_RThighLowLeg_z"
  %".66" = fmul double %"W_RHipSag_02", %".65"
  %"P_RKneeSag_x" = fadd double %".60", %".66"
  %".68" = getelementptr inbounds double, double* %"params", i64 67
  %"d_RFootmot_z" = load double, double* %".68"
  %".70" = fmul double %"W_RKneeSag_02", %"d_RFootmot_z"
  %"P_RAnkSag_x" = fadd double %"P_RKneeSag_x", %".70"
  %".72" = getelementptr inbounds double, double* %"params", i64 351
  %"dpt_r_heel_x" = load double, double* %".72"
  %".74" = fmul double %"W_RAnkSag_00", %"dpt_r_heel_x"
  %".75" = fadd double %"P_RAnkSag_x", %".74"
  %".76" = getelementptr inbounds double, double* %"params", i64 353
  %"dpt_r_heel_z" = load double, double* %".76"
  %".78" = fmul double %"W_RAnkSag_02", %"dpt_r_heel_z"
  %"PT_r_heel_x" = fadd double %".75", %".78"
  %".80" = fsub double 0x8000000000000000, %"C_FB_R2"
  %".81" = getelementptr inbounds double, double* %"trig", i64 3
  %"S_FB_R1" = load double, double* %".81"
  %"W_FB_R2_12" = fmul double %".80", %"S_FB_R1"
  %"W_FB_R2_10" = fmul double %"S_FB_R1", %"S_FB_R2"
  %".85" = getelementptr inbounds double, double* %"trig", i64 15
  %"C_FB_R1" = load double, double* %".85"
  %".87" = fmul double %"C_FB_R1", %"S_FB_R3"
  %".88" = fmul double %"C_FB_R3", %"W_FB_R2_10"
  %"W_FB_R3_10" = fadd double %".87", %".88"
  %".90" = fmul double %"C_RHipSag", %"W_FB_R3_10"
  %".91" = fmul double %"S_RHipSag", %"W_FB_R2_12"
  %"W_RHipSag_10" = fsub double %".90", %".91"
  %".93" = fmul double %"C_RHipSag", %"W_FB_R2_12"
  %".94" = fmul double %"S_RHipSag", %"W_FB_R3_10"
  %"W_RHipSag_12" = fadd double %".93", %".94"
  %".96" = fmul double %"C_RKneeSag", %"W_RHipSag_10"
  %".97" = fmul double %"S_RKneeSag", %"W_RHipSag_12"
  %"W_RKneeSag_10" = fsub double %".96", %".97"
  %".99" = fmul double %"C_RKneeSag", %"W_RHipSag_12"
  %".100" = fmul double %"S_RKneeSag", %"W_RHipSag_10"
  %"W_RKneeSag_12" = fadd double %".99", %".100"
  %".102" = fmul double %"C_RAnkSag", %"W_RKneeSag_10"
  %".103" = fmul double %"S_RAnkSag", %"W_RKneeSag_12"
  %"W_RAnkSag_10" = fsub double %".102", %".103"
  %".105" = fmul double %"C_RAnkSag", %"W_RKneeSag_12"
  %".106" = fmul double %"S_RAnkSag", %"W_RKneeSag_10"
  %"W_RAnkSag_12" = fadd double %".105", %".106"
  %".108" = fmul double %"C_FB_R1", %"C_FB_R3"
  %".109" = fmul double %"S_FB_R3", %"W_FB_R2_10"
  %"W_FB_R3_11" = fsub double %".108", %".109"
  %".111" = getelementptr inbounds double, double* %"q", i64 1
  %"q_FB_T2" = load double, double* %".111"
  %".113" = fmul double %"W_FB_R3_11", %"d_RHipMot_y"
  %"P_RHipSag_y" = fadd double %"q_FB_T2", %".113"
  %".115" = fmul double %"W_FB_R3_11", %"d_RThighUpLeg_y"
  %".116" = fadd double %"P_RHipSag_y", %".115"
  %".117" = fadd double %"d_RLowLeg_z", %"d_RThighLowLeg_z"
  %".118" = fmul double %"W_RHipSag_12", %".117"
  %"P_RKneeSag_y" = fadd double %".116", %".118"
  %".120" = fmul double %"W_RKneeSag_12", %"d_RFootmot_z"
  %"P_RAnkSag_y" = fadd double %"P_RKneeSag_y", %".120"
  %".122" = fmul double %"W_RAnkSag_10", %"dpt_r_heel_x"
  %".123" = fadd double %"P_RAnkSag_y", %".122"
  %".124" = fmul double %"W_RAnkSag_12", %"dpt_r_heel_z"
  %"PT_r_heel_y" = fadd double %".123", %".124"
  %"W_FB_R2_22" = fmul double %"C_FB_R1", %"C_FB_R2"
  %".127" = fsub double 0x8000000000000000, %"C_FB_R1"
  %"W_FB_R2_20" = fmul double %".127", %"S_FB_R2"
  %".129" = fmul double %"C_FB_R3", %"W_FB_R2_20"
  %".130" = fmul double %"S_FB_R1", %"S_FB_R3"
  %"W_FB_R3_20" = fadd double %".129", %".130"
  %".132" = fmul double %"C_RHipSag", %"W_FB_R3_20"
  %".133" = fmul double %"S_RHipSag", %"W_FB_R2_22"
  %"W_RHipSag_20" = fsub double %".132", %".133"
  %".135" = fmul double %"C_RHipSag", %"W_FB_R2_22"
  %".136" = fmul double %"S_RHipSag", %"W_FB_R3_20"
  %"W_RHipSag_22" = fadd double %".135", %".136"
  %".138" = fmul double %"C_RKneeSag", %"W_RHipSag_20"
  %".139" = fmul double %"S_RKneeSag", %"W_RHipSag_22"
  %"W_RKneeSag_20" = fsub double %".138", %".139"
  %".141" = fmul double %"C_RKneeSag", %"W_RHipSag_22"
  %".142" = fmul double %"S_RKneeSag", %"W_RHipSag_20"
  %"W_RKneeSag_22" = fadd double %".141", %".142"
  %".144" = fmul double %"C_RAnkSag", %"W_RKneeSag_20"
  %".145" = fmul double %"S_RAnkSag", %"W_RKneeSag_22"
  %"W_RAnkSag_20" = fsub double %".144", %".145"
  %".147" = fmul double %"C_RAnkSag", %"W_RKneeSag_22"
  %".148" = fmul double %"S_RAnkSag", %"W_RKneeSag_20"
  %"W_RAnkSag_22" = fadd double %".147", %".148"
  %".150" = fmul double %"C_FB_R3", %"S_FB_R1"
  %".151" = fmul double %"S_FB_R3", %"W_FB_R2_20"
  %"W_FB_R3_21" = fsub double %".150", %".151"
  %".153" = getelementptr inbounds double, double* %"q", i64 2
  %"q_FB_T3" = load double, double* %".153"
  %".155" = fmul double %"W_FB_R3_21", %"d_RHipMot_y"
  %"P_RHipSag_z" = fadd double %"q_FB_T3", %".155"
  %".157" = fmul double %"W_FB_R3_21", %"d_RThighUpLeg_y"
  %".158" = fadd double %"P_RHipSag_z", %".157"
  %".159" = fadd double %"d_RLowLeg_z", %"d_RThighLowLeg_z"
  %".160" = fmul double %"W_RHipSag_22", %".159"
  %"P_RKneeSag_z" = fadd double %".158", %".160"
  %".162" = fmul double %"W_RKneeSag_22", %"d_RFootmot_z"
  %"P_RAnkSag_z" = fadd double %"P_RKneeSag_z", %".162"
  %".164" = fmul double %"W_RAnkSag_20", %"dpt_r_heel_x"
  %".165" = fadd double %"P_RAnkSag_z", %".164"
  %".166" = fmul double %"W_RAnkSag_22", %"dpt_r_heel_z"
  %"PT_r_heel_z" = fadd double %".165", %".166"
  %".168" = getelementptr inbounds double, double* %"qd", i64 3
  %"qd_FB_R1" = load double, double* %".168"
  %"OMp_FB_R2_x" = fmul double %"C_FB_R2", %"qd_FB_R1"
  %".171" = getelementptr inbounds double, double* %"qd", i64 4
  %"qd_FB_R2" = load double, double* %".171"
  %".173" = fmul double %"C_FB_R3", %"qd_FB_R2"
  %".174" = fmul double %"OMp_FB_R2_x", %"S_FB_R3"
  %"OMp_FB_R3_y" = fsub double %".173", %".174"
  %".176" = getelementptr inbounds double, double* %"qd", i64 6
  %"qd_RHipSag" = load double, double* %".176"
  %"OM_RHipSag_y" = fadd double %"OMp_FB_R3_y", %"qd_RHipSag"
  %".179" = getelementptr inbounds double, double* %"qd", i64 7
  %"qd_RKneeSag" = load double, double* %".179"
  %"OM_RKneeSag_y" = fadd double %"OM_RHipSag_y", %"qd_RKneeSag"
  %".182" = fmul double %"C_FB_R3", %"OMp_FB_R2_x"
  %".183" = fmul double %"S_FB_R3", %"qd_FB_R2"
  %"OMp_FB_R3_x" = fadd double %".182", %".183"
  %"OMp_FB_R2_z" = fmul double %"S_FB_R2", %"qd_FB_R1"
  %".186" = getelementptr inbounds double, double* %"qd", i64 5
  %"qd_FB_R3" = load double, double* %".186"
  %"OM_FB_R3_z" = fadd double %"OMp_FB_R2_z", %"qd_FB_R3"
  %".189" = fmul double %"C_RHipSag", %"OMp_FB_R3_x"
  %".190" = fmul double %"OM_FB_R3_z", %"S_RHipSag"
  %"OMp_RHipSag_x" = fsub double %".189", %".190"
  %".192" = fmul double %"C_RHipSag", %"OM_FB_R3_z"
  %".193" = fmul double %"OMp_FB_R3_x", %"S_RHipSag"
  %"OMp_RHipSag_z" = fadd double %".192", %".193"
  %".195" = getelementptr inbounds double, double* %"qd", i64 2
  %"qd_FB_T3" = load double, double* %".195"
  %".197" = fmul double %"C_FB_R1", %"qd_FB_T3"
  %".198" = getelementptr inbounds double, double* %"qd", i64 1
  %"qd_FB_T2" = load double, double* %".198"
  %".200" = fmul double %"S_FB_R1", %"qd_FB_T2"
  %"V_FB_R1_z" = fsub double %".197", %".200"
  %".202" = fmul double %"C_FB_R2", %"V_FB_R1_z"
  %".203" = getelementptr inbounds double, double* %"qd", i64 0
  %"qd_FB_T1" = load double, double* %".203"
  %".205" = fmul double %"S_FB_R2", %"qd_FB_T1"
  %"V_FB_R2_z" = fadd double %".202", %".205"
  %".207" = fmul double %"C_FB_R1", %"qd_FB_T2"
  %".208" = fmul double %"S_FB_R1", %"qd_FB_T3"
  %"V_FB_R1_y" = fadd double %".207", %".208"
  %".210" = fmul double %"C_FB_R2", %"qd_FB_T1"
  %".211" = fmul double %"S_FB_R2", %"V_FB_R1_z"
  %"V_FB_R2_x" = fsub double %".210", %".211"
  %".213" = fmul double %"C_FB_R3", %"V_FB_R2_x"
  %".214" = fmul double %"S_FB_R3", %"V_FB_R1_y"
  %"V_FB_R3_x" = fadd double %".213", %".214"
  %".216" = fmul double %"OM_FB_R3_z", %"d_RHipMot_y"
  %".217" = fsub double %"V_FB_R3_x", %".216"
  %".218" = fmul double %"C_RHipSag", %".217"
  %".219" = fmul double %"OMp_FB_R3_x", %"d_RHipMot_y"
  %".220" = fadd double %"V_FB_R2_z", %".219"
  %".221" = fmul double %"S_RHipSag", %".220"
  %"V_RHipSag_x" = fsub double %".218", %".221"
  %".223" = fmul double %"OMp_FB_R3_x", %"d_RHipMot_y"
  %".224" = fadd double %"V_FB_R2_z", %".223"
  %".225" = fmul double %"C_RHipSag", %".224"
  %".226" = fmul double %"OM_FB_R3_z", %"d_RHipMot_y"
  %".227" = fsub double %"V_FB_R3_x", %".226"
  %".228" = fmul double %"S_RHipSag", %".227"
  %"V_RHipSag_z" = fadd double %".225", %".228"
  %".230" = fadd double %"d_RLowLeg_z", %"d_RThighLowLeg_z"
  %".231" = fmul double %"OM_RHipSag_y", %".230"
  %".232" = fadd double %"V_RHipSag_x", %".231"
  %".233" = fmul double %"OMp_RHipSag_z", %"d_RThighUpLeg_y"
  %".234" = fsub double %".232", %".233"
  %".235" = fmul double %"C_RKneeSag", %".234"
  %".236" = fmul double %"OMp_RHipSag_x", %"d_RThighUpLeg_y"
  %".237" = fadd double %"V_RHipSag_z", %".236"
  %".238" = fmul double %"S_RKneeSag", %".237"
  %"V_RKneeSag_x" = fsub double %".235", %".238"
  %".240" = fmul double %"OMp_RHipSag_x", %"d_RThighUpLeg_y"
  %".241" = fadd double %"V_RHipSag_z", %".240"
  %".242" = fmul double %"C_RKneeSag", %".241"
  %".243" = fadd double %"d_RLowLeg_z", %"d_RThighLowLeg_z"
  %".244" = fmul double %"OM_RHipSag_y", %".243"
  %".245" = fadd double %"V_RHipSag_x", %".244"
  %".246" = fmul double %"OMp_RHipSag_z", %"d_RThighUpLeg_y"
  %".247" = fsub double %".245", %".246"
  %".248" = fmul double %"S_RKneeSag", %".247"
  %"V_RKneeSag_z" = fadd double %".242", %".248"
  %".250" = fmul double %"OM_RKneeSag_y", %"d_RFootmot_z"
  %".251" = fadd double %"V_RKneeSag_x", %".250"
  %".252" = fmul double %"C_RAnkSag", %".251"
  %".253" = fmul double %"S_RAnkSag", %"V_RKneeSag_z"
  %"V_RAnkSag_x" = fsub double %".252", %".253"
  %".255" = fmul double %"C_RKneeSag", %"OMp_RHipSag_x"
  %".256" = fmul double %"OMp_RHipSag_z", %"S_RKneeSag"
  %"OMp_RKneeSag_x" = fsub double %".255", %".256"
  %".258" = fmul double %"C_FB_R3", %"V_FB_R1_y"
  %".259" = fmul double %"S_FB_R3", %"V_FB_R2_x"
  %"V_FB_R3_y" = fsub double %".258", %".259"
  %".261" = fadd double %"d_RLowLeg_z", %"d_RThighLowLeg_z"
  %".262" = fmul double %"OMp_RHipSag_x", %".261"
  %"V_RKneeSag_y" = fsub double %"V_FB_R3_y", %".262"
  %".264" = fmul double %"OMp_RKneeSag_x", %"d_RFootmot_z"
  %"V_RAnkSag_y" = fsub double %"V_RKneeSag_y", %".264"
  %".266" = fmul double %"C_RAnkSag", %"V_RKneeSag_z"
  %".267" = fmul double %"OM_RKneeSag_y", %"d_RFootmot_z"
  %".268" = fadd double %"V_RKneeSag_x", %".267"
  %".269" = fmul double %"S_RAnkSag", %".268"
  %"V_RAnkSag_z" = fadd double %".266", %".269"
  %".271" = getelementptr inbounds double, double* %"qd", i64 8
  %"qd_RAnkSag" = load double, double* %".271"
  %"OM_RAnkSag_y" = fadd double %"OM_RKneeSag_y", %"qd_RAnkSag"
  %"WD_r_heel_x" = fmul double %"OM_RAnkSag_y", %"dpt_r_heel_z"
  %".275" = fmul double %"C_RKneeSag", %"OMp_RHipSag_z"
  %".276" = fmul double %"OMp_RHipSag_x", %"S_RKneeSag"
  %"OMp_RKneeSag_z" = fadd double %".275", %".276"
  %".278" = fmul double %"C_RAnkSag", %"OMp_RKneeSag_x"
  %".279" = fmul double %"OMp_RKneeSag_z", %"S_RAnkSag"
  %"OMp_RAnkSag_x" = fsub double %".278", %".279"
  %".281" = fmul double %"C_RAnkSag", %"OMp_RKneeSag_z"
  %".282" = fmul double %"OMp_RKneeSag_x", %"S_RAnkSag"
  %"OMp_RAnkSag_z" = fadd double %".281", %".282"
  %".284" = fmul double %"OMp_RAnkSag_z", %"dpt_r_heel_x"
  %".285" = fmul double %"OMp_RAnkSag_x", %"dpt_r_heel_z"
  %"WD_r_heel_y" = fsub double %".284", %".285"
  %".287" = fsub double 0x8000000000000000, %"OM_RAnkSag_y"
  %"WD_r_heel_z" = fmul double %".287", %"dpt_r_heel_x"
  %".289" = fadd double %"V_RAnkSag_y", %"WD_r_heel_y"
  %".290" = fmul double %"W_FB_R3_01", %".289"
  %".291" = fadd double %"V_RAnkSag_x", %"WD_r_heel_x"
  %".292" = fmul double %"W_RAnkSag_00", %".291"
  %".293" = fadd double %".290", %".292"
  %".294" = fadd double %"V_RAnkSag_z", %"WD_r_heel_z"
  %".295" = fmul double %"W_RAnkSag_02", %".294"
  %"V_0" = fadd double %".293", %".295"
  %".297" = fadd double %"V_RAnkSag_y", %"WD_r_heel_y"
  %".298" = fmul double %"W_FB_R3_11", %".297"
  %".299" = fadd double %"V_RAnkSag_x", %"WD_r_heel_x"
  %".300" = fmul double %"W_RAnkSag_10", %".299"
  %".301" = fadd double %".298", %".300"
  %".302" = fadd double %"V_RAnkSag_z", %"WD_r_heel_z"
  %".303" = fmul double %"W_RAnkSag_12", %".302"
  %"V_1" = fadd double %".301", %".303"
  %".305" = fadd double %"V_RAnkSag_y", %"WD_r_heel_y"
  %".306" = fmul double %"W_FB_R3_21", %".305"
  %".307" = fadd double %"V_RAnkSag_x", %"WD_r_heel_x"
  %".308" = fmul double %"W_RAnkSag_20", %".307"
  %".309" = fadd double %".306", %".308"
  %".310" = fadd double %"V_RAnkSag_z", %"WD_r_heel_z"
  %".311" = fmul double %"W_RAnkSag_22", %".310"
  %"V_2" = fadd double %".309", %".311"
  %".313" = fmul double %"OM_RAnkSag_y", %"W_FB_R3_01"
  %".314" = fmul double %"OMp_RAnkSag_x", %"W_RAnkSag_00"
  %".315" = fadd double %".313", %".314"
  %".316" = fmul double %"OMp_RAnkSag_z", %"W_RAnkSag_02"
  %"OM_0" = fadd double %".315", %".316"
  %".318" = fmul double %"OM_RAnkSag_y", %"W_FB_R3_11"
  %".319" = fmul double %"OMp_RAnkSag_x", %"W_RAnkSag_10"
  %".320" = fadd double %".318", %".319"
  %".321" = fmul double %"OMp_RAnkSag_z", %"W_RAnkSag_12"
  %"OM_1" = fadd double %".320", %".321"
  %".323" = fmul double %"OM_RAnkSag_y", %"W_FB_R3_21"
  %".324" = fmul double %"OMp_RAnkSag_x", %"W_RAnkSag_20"
  %".325" = fadd double %".323", %".324"
  %".326" = fmul double %"OMp_RAnkSag_z", %"W_RAnkSag_22"
  %"OM_2" = fadd double %".325", %".326"
  %".328" = getelementptr inbounds double, double* %"params", i64 354
  %"dpt_r_ball_x" = load double, double* %".328"
  %".330" = fmul double %"W_RAnkSag_00", %"dpt_r_ball_x"
  %".331" = fadd double %"P_RAnkSag_x", %".330"
  %".332" = getelementptr inbounds double, double* %"params", i64 356
  %"dpt_r_ball_z" = load double, double* %".332"
  %".334" = fmul double %"W_RAnkSag_02", %"dpt_r_ball_z"
  %"PT_r_ball_x" = fadd double %".331", %".334"
  %".336" = fmul double %"W_RAnkSag_10", %"dpt_r_ball_x"
  %".337" = fadd double %"P_RAnkSag_y", %".336"
  %".338" = fmul double %"W_RAnkSag_12", %"dpt_r_ball_z"
  %"PT_r_ball_y" = fadd double %".337", %".338"
  %".340" = fmul double %"W_RAnkSag_20", %"dpt_r_ball_x"
  %".341" = fadd double %"P_RAnkSag_z", %".340"
  %".342" = fmul double %"W_RAnkSag_22", %"dpt_r_ball_z"
  %"PT_r_ball_z" = fadd double %".341", %".342"
  %"WD_r_ball_x" = fmul double %"OM_RAnkSag_y", %"dpt_r_ball_z"
  %".345" = fmul double %"OMp_RAnkSag_z", %"dpt_r_ball_x"
  %".346" = fmul double %"OMp_RAnkSag_x", %"dpt_r_ball_z"
  %"WD_r_ball_y" = fsub double %".345", %".346"
  %".348" = fsub double 0x8000000000000000, %"OM_RAnkSag_y"
  %"WD_r_ball_z" = fmul double %".348", %"dpt_r_ball_x"
  %".350" = fadd double %"V_RAnkSag_y", %"WD_r_ball_y"
  %".351" = fmul double %"W_FB_R3_01", %".350"
  %".352" = fadd double %"V_RAnkSag_x", %"WD_r_ball_x"
  %".353" = fmul double %"W_RAnkSag_00", %".352"
  %".354" = fadd double %".351", %".353"
  %".355" = fadd double %"V_RAnkSag_z", %"WD_r_ball_z"
  %".356" = fmul double %"W_RAnkSag_02", %".355"
  %"V_0_2" = fadd double %".354", %".356"
  %".358" = fadd double %"V_RAnkSag_y", %"WD_r_ball_y"
  %".359" = fmul double %"W_FB_R3_11", %".358"
  %".360" = fadd double %"V_RAnkSag_x", %"WD_r_ball_x"
  %".361" = fmul double %"W_RAnkSag_10", %".360"
  %".362" = fadd double %".359", %".361"
  %".363" = fadd double %"V_RAnkSag_z", %"WD_r_ball_z"
  %".364" = fmul double %"W_RAnkSag_12", %".363"
  %"V_1_2" = fadd double %".362", %".364"
  %".366" = fadd double %"V_RAnkSag_y", %"WD_r_ball_y"
  %".367" = fmul double %"W_FB_R3_21", %".366"
  %".368" = fadd double %"V_RAnkSag_x", %"WD_r_ball_x"
  %".369" = fmul double %"W_RAnkSag_20", %".368"
  %".370" = fadd double %".367", %".369"
  %".371" = fadd double %"V_RAnkSag_z", %"WD_r_ball_z"
  %".372" = fmul double %"W_RAnkSag_22", %".371"
  %"V_2_2" = fadd double %".370", %".372"
  %".374" = fmul double %"OM_RAnkSag_y", %"W_FB_R3_01"
  %".375" = fmul double %"OMp_RAnkSag_x", %"W_RAnkSag_00"
  %".376" = fadd double %".374", %".375"
  %".377" = fmul double %"OMp_RAnkSag_z", %"W_RAnkSag_02"
  %"OM_0_2" = fadd double %".376", %".377"
  %".379" = fmul double %"OM_RAnkSag_y", %"W_FB_R3_11"
  %".380" = fmul double %"OMp_RAnkSag_x", %"W_RAnkSag_10"
  %".381" = fadd double %".379", %".380"
  %".382" = fmul double %"OMp_RAnkSag_z", %"W_RAnkSag_12"
  %"OM_1_2" = fadd double %".381", %".382"
  %".384" = fmul double %"OM_RAnkSag_y", %"W_FB_R3_21"
  %".385" = fmul double %"OMp_RAnkSag_x", %"W_RAnkSag_20"
  %".386" = fadd double %".384", %".385"
  %".387" = fmul double %"OMp_RAnkSag_z", %"W_RAnkSag_22"
  %"OM_2_2" = fadd double %".386", %".387"
  %".389" = getelementptr inbounds double, double* %"params", i64 358
  %"dpt_r_sole_front_left_y" = load double, double* %".389"
  %".391" = fmul double %"W_FB_R3_01", %"dpt_r_sole_front_left_y"
  %".392" = fadd double %"P_RAnkSag_x", %".391"
  %".393" = getelementptr inbounds double, double* %"params", i64 357
  %"dpt_r_sole_front_left_x" = load double, double* %".393"
  %".395" = fmul double %"W_RAnkSag_00", %"dpt_r_sole_front_left_x"
  %".396" = fadd double %".392", %".395"
  %".397" = getelementptr inbounds double, double* %"params", i64 359
  %"dpt_r_sole_front_left_z" = load double, double* %".397"
  %".399" = fmul double %"W_RAnkSag_02", %"dpt_r_sole_front_left_z"
  %"PT_r_sole_front_left_x" = fadd double %".396", %".399"
  %".401" = fmul double %"W_FB_R3_11", %"dpt_r_sole_front_left_y"
  %".402" = fadd double %"P_RAnkSag_y", %".401"
  %".403" = fmul double %"W_RAnkSag_10", %"dpt_r_sole_front_left_x"
  %".404" = fadd double %".402", %".403"
  %".405" = fmul double %"W_RAnkSag_12", %"dpt_r_sole_front_left_z"
  %"PT_r_sole_front_left_y" = fadd double %".404", %".405"
  %".407" = fmul double %"W_FB_R3_21", %"dpt_r_sole_front_left_y"
  %".408" = fadd double %"P_RAnkSag_z", %".407"
  %".409" = fmul double %"W_RAnkSag_20", %"dpt_r_sole_front_left_x"
  %".410" = fadd double %".408", %".409"
  %".411" = fmul double %"W_RAnkSag_22", %"dpt_r_sole_front_left_z"
  %"PT_r_sole_front_left_z" = fadd double %".410", %".411"
  %".413" = fmul double %"OM_RAnkSag_y", %"dpt_r_sole_front_left_z"
  %".414" = fmul double %"OMp_RAnkSag_z", %"dpt_r_sole_front_left_y"
  %"WD_r_sole_front_left_x" = fsub double %".413", %".414"
  %".416" = fmul double %"OMp_RAnkSag_z", %"dpt_r_sole_front_left_x"
  %".417" = fmul double %"OMp_RAnkSag_x", %"dpt_r_sole_front_left_z"
  %"WD_r_sole_front_left_y" = fsub double %".416", %".417"
  %".419" = fmul double %"OMp_RAnkSag_x", %"dpt_r_sole_front_left_y"
  %".420" = fmul double %"OM_RAnkSag_y", %"dpt_r_sole_front_left_x"
  %"WD_r_sole_front_left_z" = fsub double %".419", %".420"
  %".422" = fadd double %"V_RAnkSag_y", %"WD_r_sole_front_left_y"
  %".423" = fmul double %"W_FB_R3_01", %".422"
  %".424" = fadd double %"V_RAnkSag_x", %"WD_r_sole_front_left_x"
  %".425" = fmul double %"W_RAnkSag_00", %".424"
  %".426" = fadd double %".423", %".425"
  %".427" = fadd double %"V_RAnkSag_z", %"WD_r_sole_front_left_z"
  %".428" = fmul double %"W_RAnkSag_02", %".427"
  %"V_0_3" = fadd double %".426", %".428"
  %".430" = fadd double %"V_RAnkSag_y", %"WD_r_sole_front_left_y"
  %".431" = fmul double %"W_FB_R3_11", %".430"
  %".432" = fadd double %"V_RAnkSag_x", %"WD_r_sole_front_left_x"
  %".433" = fmul double %"W_RAnkSag_10", %".432"
  %".434" = fadd double %".431", %".433"
  %".435" = fadd double %"V_RAnkSag_z", %"WD_r_sole_front_left_z"
  %".436" = fmul double %"W_RAnkSag_12", %".435"
  %"V_1_3" = fadd double %".434", %".436"
  %".438" = fadd double %"V_RAnkSag_y", %"WD_r_sole_front_left_y"
  %".439" = fmul double %"W_FB_R3_21", %".438"
  %".440" = fadd double %"V_RAnkSag_x", %"WD_r_sole_front_left_x"
  %".441" = fmul double %"W_RAnkSag_20", %".440"
  %".442" = fadd double %".439", %".441"
  %".443" = fadd double %"V_RAnkSag_z", %"WD_r_sole_front_left_z"
  %".444" = fmul double %"W_RAnkSag_22", %".443"
  %"V_2_3" = fadd double %".442", %".444"
  %".446" = fmul double %"OM_RAnkSag_y", %"W_FB_R3_01"
  %".447" = fmul double %"OMp_RAnkSag_x", %"W_RAnkSag_00"
  %".448" = fadd double %".446", %".447"
  %".449" = fmul double %"OMp_RAnkSag_z", %"W_RAnkSag_02"
  %"OM_0_3" = fadd double %".448", %".449"
  %".451" = fmul double %"OM_RAnkSag_y", %"W_FB_R3_11"
  %".452" = fmul double %"OMp_RAnkSag_x", %"W_RAnkSag_10"
  %".453" = fadd double %".451", %".452"
  %".454" = fmul double %"OMp_RAnkSag_z", %"W_RAnkSag_12"
  %"OM_1_3" = fadd double %".453", %".454"
  %".456" = fmul double %"OM_RAnkSag_y", %"W_FB_R3_21"
  %".457" = fmul double %"OMp_RAnkSag_x", %"W_RAnkSag_20"
  %".458" = fadd double %".456", %".457"
  %".459" = fmul double %"OMp_RAnkSag_z", %"W_RAnkSag_22"
  %"OM_2_3" = fadd double %".458", %".459"
  %".461" = getelementptr inbounds double, double* %"params", i64 361
  %"dpt_r_sole_front_right_y" = load double, double* %".461"
  %".463" = fmul double %"W_FB_R3_01", %"dpt_r_sole_front_right_y"
  %".464" = fadd double %"P_RAnkSag_x", %".463"
  %".465" = getelementptr inbounds double, double* %"params", i64 360
  %"dpt_r_sole_front_right_x" = load double, double* %".465"
  %".467" = fmul double %"W_RAnkSag_00", %"dpt_r_sole_front_right_x"
  %".468" = fadd double %".464", %".467"
  %".469" = getelementptr inbounds double, double* %"params", i64 362
  %"dpt_r_sole_front_right_z" = load double, double* %".469"
  %".471" = fmul double %"W_RAnkSag_02", %"dpt_r_sole_front_right_z"
  %"PT_r_sole_front_right_x" = fadd double %".468", %".471"
  %".473" = fmul double %"W_FB_R3_11", %"dpt_r_sole_front_right_y"
  %".474" = fadd double %"P_RAnkSag_y", %".473"
  %".475" = fmul double %"W_RAnkSag_10", %"dpt_r_sole_front_right_x"
  %".476" = fadd double %".474", %".475"
  %".477" = fmul double %"W_RAnkSag_12", %"dpt_r_sole_front_right_z"
  %"PT_r_sole_front_right_y" = fadd double %".476", %".477"
  %".479" = fmul double %"W_FB_R3_21", %"dpt_r_sole_front_right_y"
  %".480" = fadd double %"P_RAnkSag_z", %".479"
  %".481" = fmul double %"W_RAnkSag_20", %"dpt_r_sole_front_right_x"
  %".482" = fadd double %".480", %".481"
  %".483" = fmul double %"W_RAnkSag_22", %"dpt_r_sole_front_right_z"
  %"PT_r_sole_front_right_z" = fadd double %".482", %".483"
  %".485" = fmul double %"OM_RAnkSag_y", %"dpt_r_sole_front_right_z"
  %".486" = fmul double %"OMp_RAnkSag_z", %"dpt_r_sole_front_right_y"
  %"WD_r_sole_front_right_x" = fsub double %".485", %".486"
  %".488" = fmul double %"OMp_RAnkSag_z", %"dpt_r_sole_front_right_x"
  %".489" = fmul double %"OMp_RAnkSag_x", %"dpt_r_sole_front_right_z"
  %"WD_r_sole_front_right_y" = fsub double %".488", %".489"
  %".491" = fmul double %"OMp_RAnkSag_x", %"dpt_r_sole_front_right_y"
  %".492" = fmul double %"OM_RAnkSag_y", %"dpt_r_sole_front_right_x"
  %"WD_r_sole_front_right_z" = fsub double %".491", %".492"
  %".494" = fadd double %"V_RAnkSag_y", %"WD_r_sole_front_right_y"
  %".495" = fmul double %"W_FB_R3_01", %".494"
  %".496" = fadd double %"V_RAnkSag_x", %"WD_r_sole_front_right_x"
  %".497" = fmul double %"W_RAnkSag_00", %".496"
  %".498" = fadd double %".495", %".497"
  %".499" = fadd double %"V_RAnkSag_z", %"WD_r_sole_front_right_z"
  %".500" = fmul double %"W_RAnkSag_02", %".499"
  %"V_0_4" = fadd double %".498", %".500"
  %".502" = fadd double %"V_RAnkSag_y", %"WD_r_sole_front_right_y"
  %".503" = fmul double %"W_FB_R3_11", %".502"
  %".504" = fadd double %"V_RAnkSag_x", %"WD_r_sole_front_right_x"
  %".505" = fmul double %"W_RAnkSag_10", %".504"
  %".506" = fadd double %".503", %".505"
  %".507" = fadd double %"V_RAnkSag_z", %"WD_r_sole_front_right_z"
  %".508" = fmul double %"W_RAnkSag_12", %".507"
  %"V_1_4" = fadd double %".506", %".508"
  %".510" = fadd double %"V_RAnkSag_y", %"WD_r_sole_front_right_y"
  %".511" = fmul double %"W_FB_R3_21", %".510"
  %".512" = fadd double %"V_RAnkSag_x", %"WD_r_sole_front_right_x"
  %".513" = fmul double %"W_RAnkSag_20", %".512"
  %".514" = fadd double %".511", %".513"
  %".515" = fadd double %"V_RAnkSag_z", %"WD_r_sole_front_right_z"
  %".516" = fmul double %"W_RAnkSag_22", %".515"
  %"V_2_4" = fadd double %".514", %".516"
  %".518" = fmul double %"OM_RAnkSag_y", %"W_FB_R3_01"
  %".519" = fmul double %"OMp_RAnkSag_x", %"W_RAnkSag_00"
  %".520" = fadd double %".518", %".519"
  %".521" = fmul double %"OMp_RAnkSag_z", %"W_RAnkSag_02"
  %"OM_0_4" = fadd double %".520", %".521"
  %".523" = fmul double %"OM_RAnkSag_y", %"W_FB_R3_11"
  %".524" = fmul double %"OMp_RAnkSag_x", %"W_RAnkSag_10"
  %".525" = fadd double %".523", %".524"
  %".526" = fmul double %"OMp_RAnkSag_z", %"W_RAnkSag_12"
  %"OM_1_4" = fadd double %".525", %".526"
  %".528" = fmul double %"OM_RAnkSag_y", %"W_FB_R3_21"
  %".529" = fmul double %"OMp_RAnkSag_x", %"W_RAnkSag_20"
  %".530" = fadd double %".528", %".529"
  %".531" = fmul double %"OMp_RAnkSag_z", %"W_RAnkSag_22"
  %"OM_2_4" = fadd double %".530", %".531"
  %".533" = getelementptr inbounds double, double* %"params", i64 364
  %"dpt_r_sole_back_left_y" = load double, double* %".533"
  %".535" = fmul double %"W_FB_R3_01", %"dpt_r_sole_back_left_y"
  %".536" = fadd double %"P_RAnkSag_x", %".535"
  %".537" = getelementptr inbounds double, double* %"params", i64 363
  %"dpt_r_sole_back_left_x" = load double, double* %".537"
  %".539" = fmul double %"W_RAnkSag_00", %"dpt_r_sole_back_left_x"
  %".540" = fadd double %".536", %".539"
  %".541" = getelementptr inbounds double, double* %"params", i64 365
  %"dpt_r_sole_back_left_z" = load double, double* %".541"
  %".543" = fmul double %"W_RAnkSag_02", %"dpt_r_sole_back_left_z"
  %"PT_r_sole_back_left_x" = fadd double %".540", %".543"
  %".545" = fmul double %"W_FB_R3_11", %"dpt_r_sole_back_left_y"
  %".546" = fadd double %"P_RAnkSag_y", %".545"
  %".547" = fmul double %"W_RAnkSag_10", %"dpt_r_sole_back_left_x"
  %".548" = fadd double %".546", %".547"
  %".549" = fmul double %"W_RAnkSag_12", %"dpt_r_sole_back_left_z"
  %"PT_r_sole_back_left_y" = fadd double %".548", %".549"
  %".551" = fmul double %"W_FB_R3_21", %"dpt_r_sole_back_left_y"
  %".552" = fadd double %"P_RAnkSag_z", %".551"
  %".553" = fmul double %"W_RAnkSag_20", %"dpt_r_sole_back_left_x"
  %".554" = fadd double %".552", %".553"
  %".555" = fmul double %"W_RAnkSag_22", %"dpt_r_sole_back_left_z"
  %"PT_r_sole_back_left_z" = fadd double %".554", %".555"
  %".557" = fmul double %"OM_RAnkSag_y", %"dpt_r_sole_back_left_z"
  %".558" = fmul double %"OMp_RAnkSag_z", %"dpt_r_sole_back_left_y"
  %"WD_r_sole_back_left_x" = fsub double %".557", %".558"
  %".560" = fmul double %"OMp_RAnkSag_z", %"dpt_r_sole_back_left_x"
  %".561" = fmul double %"OMp_RAnkSag_x", %"dpt_r_sole_back_left_z"
  %"WD_r_sole_back_left_y" = fsub double %".560", %".561"
  %".563" = fmul double %"OMp_RAnkSag_x", %"dpt_r_sole_back_left_y"
  %".564" = fmul double %"OM_RAnkSag_y", %"dpt_r_sole_back_left_x"
  %"WD_r_sole_back_left_z" = fsub double %".563", %".564"
  %".566" = fadd double %"V_RAnkSag_y", %"WD_r_sole_back_left_y"
  %".567" = fmul double %"W_FB_R3_01", %".566"
  %".568" = fadd double %"V_RAnkSag_x", %"WD_r_sole_back_left_x"
  %".569" = fmul double %"W_RAnkSag_00", %".568"
  %".570" = fadd double %".567", %".569"
  %".571" = fadd double %"V_RAnkSag_z", %"WD_r_sole_back_left_z"
  %".572" = fmul double %"W_RAnkSag_02", %".571"
  %"V_0_5" = fadd double %".570", %".572"
  %".574" = fadd double %"V_RAnkSag_y", %"WD_r_sole_back_left_y"
  %".575" = fmul double %"W_FB_R3_11", %".574"
  %".576" = fadd double %"V_RAnkSag_x", %"WD_r_sole_back_left_x"
  %".577" = fmul double %"W_RAnkSag_10", %".576"
  %".578" = fadd double %".575", %".577"
  %".579" = fadd double %"V_RAnkSag_z", %"WD_r_sole_back_left_z"
  %".580" = fmul double %"W_RAnkSag_12", %".579"
  %"V_1_5" = fadd double %".578", %".580"
  %".582" = fadd double %"V_RAnkSag_y", %"WD_r_sole_back_left_y"
  %".583" = fmul double %"W_FB_R3_21", %".582"
  %".584" = fadd double %"V_RAnkSag_x", %"WD_r_sole_back_left_x"
  %".585" = fmul double %"W_RAnkSag_20", %".584"
  %".586" = fadd double %".583", %".585"
  %".587" = fadd double %"V_RAnkSag_z", %"WD_r_sole_back_left_z"
  %".588" = fmul double %"W_RAnkSag_22", %".587"
  %"V_2_5" = fadd double %".586", %".588"
  %".590" = fmul double %"OM_RAnkSag_y", %"W_FB_R3_01"
  %".591" = fmul double %"OMp_RAnkSag_x", %"W_RAnkSag_00"
  %".592" = fadd double %".590", %".591"
  %".593" = fmul double %"OMp_RAnkSag_z", %"W_RAnkSag_02"
  %"OM_0_5" = fadd double %".592", %".593"
  %".595" = fmul double %"OM_RAnkSag_y", %"W_FB_R3_11"
  %".596" = fmul double %"OMp_RAnkSag_x", %"W_RAnkSag_10"
  %".597" = fadd double %".595", %".596"
  %".598" = fmul double %"OMp_RAnkSag_z", %"W_RAnkSag_12"
  %"OM_1_5" = fadd double %".597", %".598"
  %".600" = fmul double %"OM_RAnkSag_y", %"W_FB_R3_21"
  %".601" = fmul double %"OMp_RAnkSag_x", %"W_RAnkSag_20"
  %".602" = fadd double %".600", %".601"
  %".603" = fmul double %"OMp_RAnkSag_z", %"W_RAnkSag_22"
  %"OM_2_5" = fadd double %".602", %".603"
  %".605" = getelementptr inbounds double, double* %"params", i64 367
  %"dpt_r_sole_back_right_y" = load double, double* %".605"
  %".607" = fmul double %"W_FB_R3_01", %"dpt_r_sole_back_right_y"
  %".608" = fadd double %"P_RAnkSag_x", %".607"
  %".609" = getelementptr inbounds double, double* %"params", i64 366
  %"dpt_r_sole_back_right_x" = load double, double* %".609"
  %".611" = fmul double %"W_RAnkSag_00", %"dpt_r_sole_back_right_x"
  %".612" = fadd double %".608", %".611"
  %".613" = getelementptr inbounds double, double* %"params", i64 368
  %"dpt_r_sole_back_right_z" = load double, double* %".613"
  %".615" = fmul double %"W_RAnkSag_02", %"dpt_r_sole_back_right_z"
  %"PT_r_sole_back_right_x" = fadd double %".612", %".615"
  %".617" = fmul double %"W_FB_R3_11", %"dpt_r_sole_back_right_y"
  %".618" = fadd double %"P_RAnkSag_y", %".617"
  %".619" = fmul double %"W_RAnkSag_10", %"dpt_r_sole_back_right_x"
  %".620" = fadd double %".618", %".619"
  %".621" = fmul double %"W_RAnkSag_12", %"dpt_r_sole_back_right_z"
  %"PT_r_sole_back_right_y" = fadd double %".620", %".621"
  %".623" = fmul double %"W_FB_R3_21", %"dpt_r_sole_back_right_y"
  %".624" = fadd double %"P_RAnkSag_z", %".623"
  %".625" = fmul double %"W_RAnkSag_20", %"dpt_r_sole_back_right_x"
  %".626" = fadd double %".624", %".625"
  %".627" = fmul double %"W_RAnkSag_22", %"dpt_r_sole_back_right_z"
  %"PT_r_sole_back_right_z" = fadd double %".626", %".627"
  %".629" = fmul double %"OM_RAnkSag_y", %"dpt_r_sole_back_right_z"
  %".630" = fmul double %"OMp_RAnkSag_z", %"dpt_r_sole_back_right_y"
  %"WD_r_sole_back_right_x" = fsub double %".629", %".630"
  %".632" = fmul double %"OMp_RAnkSag_z", %"dpt_r_sole_back_right_x"
  %".633" = fmul double %"OMp_RAnkSag_x", %"dpt_r_sole_back_right_z"
  %"WD_r_sole_back_right_y" = fsub double %".632", %".633"
  %".635" = fmul double %"OMp_RAnkSag_x", %"dpt_r_sole_back_right_y"
  %".636" = fmul double %"OM_RAnkSag_y", %"dpt_r_sole_back_right_x"
  %"WD_r_sole_back_right_z" = fsub double %".635", %".636"
  %".638" = fadd double %"V_RAnkSag_y", %"WD_r_sole_back_right_y"
  %".639" = fmul double %"W_FB_R3_01", %".638"
  %".640" = fadd double %"V_RAnkSag_x", %"WD_r_sole_back_right_x"
  %".641" = fmul double %"W_RAnkSag_00", %".640"
  %".642" = fadd double %".639", %".641"
  %".643" = fadd double %"V_RAnkSag_z", %"WD_r_sole_back_right_z"
  %".644" = fmul double %"W_RAnkSag_02", %".643"
  %"V_0_6" = fadd double %".642", %".644"
  %".646" = fadd double %"V_RAnkSag_y", %"WD_r_sole_back_right_y"
  %".647" = fmul double %"W_FB_R3_11", %".646"
  %".648" = fadd double %"V_RAnkSag_x", %"WD_r_sole_back_right_x"
  %".649" = fmul double %"W_RAnkSag_10", %".648"
  %".650" = fadd double %".647", %".649"
  %".651" = fadd double %"V_RAnkSag_z", %"WD_r_sole_back_right_z"
  %".652" = fmul double %"W_RAnkSag_12", %".651"
  %"V_1_6" = fadd double %".650", %".652"
  %".654" = fadd double %"V_RAnkSag_y", %"WD_r_sole_back_right_y"
  %".655" = fmul double %"W_FB_R3_21", %".654"
  %".656" = fadd double %"V_RAnkSag_x", %"WD_r_sole_back_right_x"
  %".657" = fmul double %"W_RAnkSag_20", %".656"
  %".658" = fadd double %".655", %".657"
  %".659" = fadd double %"V_RAnkSag_z", %"WD_r_sole_back_right_z"
  %".660" = fmul double %"W_RAnkSag_22", %".659"
  %"V_2_6" = fadd double %".658", %".660"
  %".662" = fmul double %"OM_RAnkSag_y", %"W_FB_R3_01"
  %".663" = fmul double %"OMp_RAnkSag_x", %"W_RAnkSag_00"
  %".664" = fadd double %".662", %".663"
  %".665" = fmul double %"OMp_RAnkSag_z", %"W_RAnkSag_02"
  %"OM_0_6" = fadd double %".664", %".665"
  %".667" = fmul double %"OM_RAnkSag_y", %"W_FB_R3_11"
  %".668" = fmul double %"OMp_RAnkSag_x", %"W_RAnkSag_10"
  %".669" = fadd double %".667", %".668"
  %".670" = fmul double %"OMp_RAnkSag_z", %"W_RAnkSag_12"
  %"OM_1_6" = fadd double %".669", %".670"
  %".672" = fmul double %"OM_RAnkSag_y", %"W_FB_R3_21"
  %".673" = fmul double %"OMp_RAnkSag_x", %"W_RAnkSag_20"
  %".674" = fadd double %".672", %".673"
  %".675" = fmul double %"OMp_RAnkSag_z", %"W_RAnkSag_22"
  %"OM_2_6" = fadd double %".674", %".675"
  %".677" = getelementptr inbounds double, double* %"params", i64 371
  %"dpt_r_sole_z" = load double, double* %".677"
  %".679" = fmul double %"W_RAnkSag_02", %"dpt_r_sole_z"
  %"PT_r_sole_x" = fadd double %"P_RAnkSag_x", %".679"
  %".681" = fmul double %"W_RAnkSag_12", %"dpt_r_sole_z"
  %"PT_r_sole_y" = fadd double %"P_RAnkSag_y", %".681"
  %".683" = fmul double %"W_RAnkSag_22", %"dpt_r_sole_z"
  %"PT_r_sole_z" = fadd double %"P_RAnkSag_z", %".683"
  %"WD_r_sole_x" = fmul double %"OM_RAnkSag_y", %"dpt_r_sole_z"
  %".686" = fsub double 0x8000000000000000, %"OMp_RAnkSag_x"
  %"WD_r_sole_y" = fmul double %".686", %"dpt_r_sole_z"
  %".688" = fmul double %"V_RAnkSag_z", %"W_RAnkSag_02"
  %".689" = fadd double %"V_RAnkSag_y", %"WD_r_sole_y"
  %".690" = fmul double %"W_FB_R3_01", %".689"
  %".691" = fadd double %".688", %".690"
  %".692" = fadd double %"V_RAnkSag_x", %"WD_r_sole_x"
  %".693" = fmul double %"W_RAnkSag_00", %".692"
  %"V_0_7" = fadd double %".691", %".693"
  %".695" = fmul double %"V_RAnkSag_z", %"W_RAnkSag_12"
  %".696" = fadd double %"V_RAnkSag_y", %"WD_r_sole_y"
  %".697" = fmul double %"W_FB_R3_11", %".696"
  %".698" = fadd double %".695", %".697"
  %".699" = fadd double %"V_RAnkSag_x", %"WD_r_sole_x"
  %".700" = fmul double %"W_RAnkSag_10", %".699"
  %"V_1_7" = fadd double %".698", %".700"
  %".702" = fmul double %"V_RAnkSag_z", %"W_RAnkSag_22"
  %".703" = fadd double %"V_RAnkSag_y", %"WD_r_sole_y"
  %".704" = fmul double %"W_FB_R3_21", %".703"
  %".705" = fadd double %".702", %".704"
  %".706" = fadd double %"V_RAnkSag_x", %"WD_r_sole_x"
  %".707" = fmul double %"W_RAnkSag_20", %".706"
  %"V_2_7" = fadd double %".705", %".707"
  %".709" = fmul double %"OM_RAnkSag_y", %"W_FB_R3_01"
  %".710" = fmul double %"OMp_RAnkSag_x", %"W_RAnkSag_00"
  %".711" = fadd double %".709", %".710"
  %".712" = fmul double %"OMp_RAnkSag_z", %"W_RAnkSag_02"
  %"OM_0_7" = fadd double %".711", %".712"
  %".714" = fmul double %"OM_RAnkSag_y", %"W_FB_R3_11"
  %".715" = fmul double %"OMp_RAnkSag_x", %"W_RAnkSag_10"
  %".716" = fadd double %".714", %".715"
  %".717" = fmul double %"OMp_RAnkSag_z", %"W_RAnkSag_12"
  %"OM_1_7" = fadd double %".716", %".717"
  %".719" = fmul double %"OM_RAnkSag_y", %"W_FB_R3_21"
  %".720" = fmul double %"OMp_RAnkSag_x", %"W_RAnkSag_20"
  %".721" = fadd double %".719", %".720"
  %".722" = fmul double %"OMp_RAnkSag_z", %"W_RAnkSag_22"
  %"OM_2_7" = fadd double %".721", %".722"
  %".724" = getelementptr inbounds double, double* %"params", i64 374
  %"dpt_r_leg_ft_z" = load double, double* %".724"
  %".726" = fmul double %"W_RAnkSag_02", %"dpt_r_leg_ft_z"
  %"PT_r_leg_ft_x" = fadd double %"P_RAnkSag_x", %".726"
  %".728" = fmul double %"W_RAnkSag_12", %"dpt_r_leg_ft_z"
  %"PT_r_leg_ft_y" = fadd double %"P_RAnkSag_y", %".728"
  %".730" = fmul double %"W_RAnkSag_22", %"dpt_r_leg_ft_z"
  %"PT_r_leg_ft_z" = fadd double %"P_RAnkSag_z", %".730"
  %"WD_r_leg_ft_x" = fmul double %"OM_RAnkSag_y", %"dpt_r_leg_ft_z"
  %".733" = fsub double 0x8000000000000000, %"OMp_RAnkSag_x"
  %"WD_r_leg_ft_y" = fmul double %".733", %"dpt_r_leg_ft_z"
  %".735" = fmul double %"V_RAnkSag_z", %"W_RAnkSag_02"
  %".736" = fadd double %"V_RAnkSag_y", %"WD_r_leg_ft_y"
  %".737" = fmul double %"W_FB_R3_01", %".736"
  %".738" = fadd double %".735", %".737"
  %".739" = fadd double %"V_RAnkSag_x", %"WD_r_leg_ft_x"
  %".740" = fmul double %"W_RAnkSag_00", %".739"
  %"V_0_8" = fadd double %".738", %".740"
  %".742" = fmul double %"V_RAnkSag_z", %"W_RAnkSag_12"
  %".743" = fadd double %"V_RAnkSag_y", %"WD_r_leg_ft_y"
  %".744" = fmul double %"W_FB_R3_11", %".743"
  %".745" = fadd double %".742", %".744"
  %".746" = fadd double %"V_RAnkSag_x", %"WD_r_leg_ft_x"
  %".747" = fmul double %"W_RAnkSag_10", %".746"
  %"V_1_8" = fadd double %".745", %".747"
  %".749" = fmul double %"V_RAnkSag_z", %"W_RAnkSag_22"
  %".750" = fadd double %"V_RAnkSag_y", %"WD_r_leg_ft_y"
  %".751" = fmul double %"W_FB_R3_21", %".750"
  %".752" = fadd double %".749", %".751"
  %".753" = fadd double %"V_RAnkSag_x", %"WD_r_leg_ft_x"
  %".754" = fmul double %"W_RAnkSag_20", %".753"
  %"V_2_8" = fadd double %".752", %".754"
  %".756" = fmul double %"OM_RAnkSag_y", %"W_FB_R3_01"
  %".757" = fmul double %"OMp_RAnkSag_x", %"W_RAnkSag_00"
  %".758" = fadd double %".756", %".757"
  %".759" = fmul double %"OMp_RAnkSag_z", %"W_RAnkSag_02"
  %"OM_0_8" = fadd double %".758", %".759"
  %".761" = fmul double %"OM_RAnkSag_y", %"W_FB_R3_11"
  %".762" = fmul double %"OMp_RAnkSag_x", %"W_RAnkSag_10"
  %".763" = fadd double %".761", %".762"
  %".764" = fmul double %"OMp_RAnkSag_z", %"W_RAnkSag_12"
  %"OM_1_8" = fadd double %".763", %".764"
  %".766" = fmul double %"OM_RAnkSag_y", %"W_FB_R3_21"
  %".767" = fmul double %"OMp_RAnkSag_x", %"W_RAnkSag_20"
  %".768" = fadd double %".766", %".767"
  %".769" = fmul double %"OMp_RAnkSag_z", %"W_RAnkSag_22"
  %"OM_2_8" = fadd double %".768", %".769"
  %".771" = fmul double %"V_RAnkSag_x", %"W_RAnkSag_00"
  %".772" = fmul double %"V_RAnkSag_y", %"W_FB_R3_01"
  %".773" = fadd double %".771", %".772"
  %".774" = fmul double %"V_RAnkSag_z", %"W_RAnkSag_02"
  %"V_0_9" = fadd double %".773", %".774"
  %".776" = fmul double %"V_RAnkSag_x", %"W_RAnkSag_10"
  %".777" = fmul double %"V_RAnkSag_y", %"W_FB_R3_11"
  %".778" = fadd double %".776", %".777"
  %".779" = fmul double %"V_RAnkSag_z", %"W_RAnkSag_12"
  %"V_1_9" = fadd double %".778", %".779"
  %".781" = fmul double %"V_RAnkSag_x", %"W_RAnkSag_20"
  %".782" = fmul double %"V_RAnkSag_y", %"W_FB_R3_21"
  %".783" = fadd double %".781", %".782"
  %".784" = fmul double %"V_RAnkSag_z", %"W_RAnkSag_22"
  %"V_2_9" = fadd double %".783", %".784"
  %".786" = fmul double %"OM_RAnkSag_y", %"W_FB_R3_01"
  %".787" = fmul double %"OMp_RAnkSag_x", %"W_RAnkSag_00"
  %".788" = fadd double %".786", %".787"
  %".789" = fmul double %"OMp_RAnkSag_z", %"W_RAnkSag_02"
  %"OM_0_9" = fadd double %".788", %".789"
  %".791" = fmul double %"OM_RAnkSag_y", %"W_FB_R3_11"
  %".792" = fmul double %"OMp_RAnkSag_x", %"W_RAnkSag_10"
  %".793" = fadd double %".791", %".792"
  %".794" = fmul double %"OMp_RAnkSag_z", %"W_RAnkSag_12"
  %"OM_1_9" = fadd double %".793", %".794"
  %".796" = fmul double %"OM_RAnkSag_y", %"W_FB_R3_21"
  %".797" = fmul double %"OMp_RAnkSag_x", %"W_RAnkSag_20"
  %".798" = fadd double %".796", %".797"
  %".799" = fmul double %"OMp_RAnkSag_z", %"W_RAnkSag_22"
  %"OM_2_9" = fadd double %".798", %".799"
  %".801" = getelementptr inbounds double, double* %"trig", i64 21
  %"C_LHipSag" = load double, double* %".801"
  %".803" = fmul double %"C_LHipSag", %"W_FB_R3_00"
  %".804" = getelementptr inbounds double, double* %"trig", i64 9
  %"S_LHipSag" = load double, double* %".804"
  %".806" = fmul double %"S_FB_R2", %"S_LHipSag"
  %"W_LHipSag_00" = fsub double %".803", %".806"
  %".808" = fmul double %"C_LHipSag", %"S_FB_R2"
  %".809" = fmul double %"S_LHipSag", %"W_FB_R3_00"
  %"W_LHipSag_02" = fadd double %".808", %".809"
  %".811" = getelementptr inbounds double, double* %"trig", i64 22
  %"C_LKneeSag" = load double, double* %".811"
  %".813" = fmul double %"C_LKneeSag", %"W_LHipSag_00"
  %".814" = getelementptr inbounds double, double* %"trig", i64 10
  %"S_LKneeSag" = load double, double* %".814"
  %".816" = fmul double %"S_LKneeSag", %"W_LHipSag_02"
  %"W_LKneeSag_00" = fsub double %".813", %".816"
  %".818" = fmul double %"C_LKneeSag", %"W_LHipSag_02"
  %".819" = fmul double %"S_LKneeSag", %"W_LHipSag_00"
  %"W_LKneeSag_02" = fadd double %".818", %".819"
  %".821" = getelementptr inbounds double, double* %"trig", i64 23
  %"C_LAnkSag" = load double, double* %".821"
  %".823" = fmul double %"C_LAnkSag", %"W_LKneeSag_00"
  %".824" = getelementptr inbounds double, double* %"trig", i64 11
  %"S_LAnkSag" = load double, double* %".824"
  %".826" = fmul double %"S_LAnkSag", %"W_LKneeSag_02"
  %"W_LAnkSag_00" = fsub double %".823", %".826"
  %".828" = fmul double %"C_LAnkSag", %"W_LKneeSag_02"
  %".829" = fmul double %"S_LAnkSag", %"W_LKneeSag_00"
  %"W_LAnkSag_02" = fadd double %".828", %".829"
  %".831" = getelementptr inbounds double, double* %"params", i64 92
  %"d_LHipMot_y" = load double, double* %".831"
  %".833" = fmul double %"W_FB_R3_01", %"d_LHipMot_y"
  %"P_LHipSag_x" = fadd double %"q_FB_T1", %".833"
  %".835" = getelementptr inbounds double, double* %"params", i64 105
  %"d_LThighUpLeg_y" = load double, double* %".835"
  %".837" = fmul double %"W_FB_R3_01", %"d_LThighUpLeg_y"
  %".838" = fadd double %"P_LHipSag_x", %".837"
  %".839" = getelementptr inbounds double, double* %"params", i64 132
  %"d_LLowLeg_z" = load double, double* %".839"
  %".841" = getelementptr inbounds double, double* %"params", i64 119
  %"d_LThighLowLeg_z" = load double, double* %".841"
  %".843" = fadd double %"d_LLowLeg_z", %"d_LThighLowLeg_z"
  %".844" = fmul double %"W_LHipSag_02", %".843"
  %"P_LKneeSag_x" = fadd double %".838", %".844"
  %".846" = getelementptr inbounds double, double* %"params", i64 145
  %"d_LFootmot_z" = load double, double* %".846"
  %".848" = fmul double %"W_LKneeSag_02", %"d_LFootmot_z"
  %"P_LAnkSag_x" = fadd double %"P_LKneeSag_x", %".848"
  %".850" = getelementptr inbounds double, double* %"params", i64 378
  %"dpt_l_heel_x" = load double, double* %".850"
  %".852" = fmul double %"W_LAnkSag_00", %"dpt_l_heel_x"
  %".853" = fadd double %"P_LAnkSag_x", %".852"
  %".854" = getelementptr inbounds double, double* %"params", i64 380
  %"dpt_l_heel_z" = load double, double* %".854"
  %".856" = fmul double %"W_LAnkSag_02", %"dpt_l_heel_z"
  %"PT_l_heel_x" = fadd double %".853", %".856"
  %".858" = fmul double %"C_LHipSag", %"W_FB_R3_10"
  %".859" = fmul double %"S_LHipSag", %"W_FB_R2_12"
  %"W_LHipSag_10" = fsub double %".858", %".859"
  %".861" = fmul double %"C_LHipSag", %"W_FB_R2_12"
  %".862" = fmul double %"S_LHipSag", %"W_FB_R3_10"
  %"W_LHipSag_12" = fadd double %".861", %".862"
  %".864" = fmul double %"C_LKneeSag", %"W_LHipSag_10"
  %".865" = fmul double %"S_LKneeSag", %"W_LHipSag_12"
  %"W_LKneeSag_10" = fsub double %".864", %".865"
  %".867" = fmul double %"C_LKneeSag", %"W_LHipSag_12"
  %".868" = fmul double %"S_LKneeSag", %"W_LHipSag_10"
  %"W_LKneeSag_12" = fadd double %".867", %".868"
  %".870" = fmul double %"C_LAnkSag", %"W_LKneeSag_10"
  %".871" = fmul double %"S_LAnkSag", %"W_LKneeSag_12"
  %"W_LAnkSag_10" = fsub double %".870", %".871"
  %".873" = fmul double %"C_LAnkSag", %"W_LKneeSag_12"
  %".874" = fmul double %"S_LAnkSag", %"W_LKneeSag_10"
  %"W_LAnkSag_12" = fadd double %".873", %".874"
  %".876" = fmul double %"W_FB_R3_11", %"d_LHipMot_y"
  %"P_LHipSag_y" = fadd double %"q_FB_T2", %".876"
  %".878" = fmul double %"W_FB_R3_11", %"d_LThighUpLeg_y"
  %".879" = fadd double %"P_LHipSag_y", %".878"
  %".880" = fadd double %"d_LLowLeg_z", %"d_LThighLowLeg_z"
  %".881" = fmul double %"W_LHipSag_12", %".880"
  %"P_LKneeSag_y" = fadd double %".879", %".881"
  %".883" = fmul double %"W_LKneeSag_12", %"d_LFootmot_z"
  %"P_LAnkSag_y" = fadd double %"P_LKneeSag_y", %".883"
  %".885" = fmul double %"W_LAnkSag_10", %"dpt_l_heel_x"
  %".886" = fadd double %"P_LAnkSag_y", %".885"
  %".887" = fmul double %"W_LAnkSag_12", %"dpt_l_heel_z"
  %"PT_l_heel_y" = fadd double %".886", %".887"
  %".889" = fmul double %"C_LHipSag", %"W_FB_R3_20"
  %".890" = fmul double %"S_LHipSag", %"W_FB_R2_22"
  %"W_LHipSag_20" = fsub double %".889", %".890"
  %".892" = fmul double %"C_LHipSag", %"W_FB_R2_22"
  %".893" = fmul double %"S_LHipSag", %"W_FB_R3_20"
  %"W_LHipSag_22" = fadd double %".892", %".893"
  %".895" = fmul double %"C_LKneeSag", %"W_LHipSag_20"
  %".896" = fmul double %"S_LKneeSag", %"W_LHipSag_22"
  %"W_LKneeSag_20" = fsub double %".895", %".896"
  %".898" = fmul double %"C_LKneeSag", %"W_LHipSag_22"
  %".899" = fmul double %"S_LKneeSag", %"W_LHipSag_20"
  %"W_LKneeSag_22" = fadd double %".898", %".899"
  %".901" = fmul double %"C_LAnkSag", %"W_LKneeSag_20"
  %".902" = fmul double %"S_LAnkSag", %"W_LKneeSag_22"
  %"W_LAnkSag_20" = fsub double %".901", %".902"
  %".904" = fmul double %"C_LAnkSag", %"W_LKneeSag_22"
  %".905" = fmul double %"S_LAnkSag", %"W_LKneeSag_20"
  %"W_LAnkSag_22" = fadd double %".904", %".905"
  %".907" = fmul double %"W_FB_R3_21", %"d_LHipMot_y"
  %"P_LHipSag_z" = fadd double %"q_FB_T3", %".907"
  %".909" = fmul double %"W_FB_R3_21", %"d_LThighUpLeg_y"
  %".910" = fadd double %"P_LHipSag_z", %".909"
  %".911" = fadd double %"d_LLowLeg_z", %"d_LThighLowLeg_z"
  %".912" = fmul double %"W_LHipSag_22", %".911"
  %"P_LKneeSag_z" = fadd double %".910", %".912"
  %".914" = fmul double %"W_LKneeSag_22", %"d_LFootmot_z"
  %"P_LAnkSag_z" = fadd double %"P_LKneeSag_z", %".914"
  %".916" = fmul double %"W_LAnkSag_20", %"dpt_l_heel_x"
  %".917" = fadd double %"P_LAnkSag_z", %".916"
  %".918" = fmul double %"W_LAnkSag_22", %"dpt_l_heel_z"
  %"PT_l_heel_z" = fadd double %".917", %".918"
  %".920" = getelementptr inbounds double, double* %"qd", i64 9
  %"qd_LHipSag" = load double, double* %".920"
  %"OM_LHipSag_y" = fadd double %"OMp_FB_R3_y", %"qd_LHipSag"
  %".923" = getelementptr inbounds double, double* %"qd", i64 10
  %"qd_LKneeSag" = load double, double* %".923"
  %"OM_LKneeSag_y" = fadd double %"OM_LHipSag_y", %"qd_LKneeSag"
  %".926" = fmul double %"C_LHipSag", %"OMp_FB_R3_x"
  %".927" = fmul double %"OM_FB_R3_z", %"S_LHipSag"
  %"OMp_LHipSag_x" = fsub double %".926", %".927"
  %".929" = fmul double %"C_LHipSag", %"OM_FB_R3_z"
  %".930" = fmul double %"OMp_FB_R3_x", %"S_LHipSag"
  %"OMp_LHipSag_z" = fadd double %".929", %".930"
  %".932" = fmul double %"OM_FB_R3_z", %"d_LHipMot_y"
  %".933" = fsub double %"V_FB_R3_x", %".932"
  %".934" = fmul double %"C_LHipSag", %".933"
  %".935" = fmul double %"OMp_FB_R3_x", %"d_LHipMot_y"
  %".936" = fadd double %"V_FB_R2_z", %".935"
  %".937" = fmul double %"S_LHipSag", %".936"
  %"V_LHipSag_x" = fsub double %".934", %".937"
  %".939" = fmul double %"OMp_FB_R3_x", %"d_LHipMot_y"
  %".940" = fadd double %"V_FB_R2_z", %".939"
  %".941" = fmul double %"C_LHipSag", %".940"
  %".942" = fmul double %"OM_FB_R3_z", %"d_LHipMot_y"
  %".943" = fsub double %"V_FB_R3_x", %".942"
  %".944" = fmul double %"S_LHipSag", %".943"
  %"V_LHipSag_z" = fadd double %".941", %".944"
  %".946" = fadd double %"d_LLowLeg_z", %"d_LThighLowLeg_z"
  %".947" = fmul double %"OM_LHipSag_y", %".946"
  %".948" = fadd double %"V_LHipSag_x", %".947"
  %".949" = fmul double %"OMp_LHipSag_z", %"d_LThighUpLeg_y"
  %".950" = fsub double %".948", %".949"
  %".951" = fmul double %"C_LKneeSag", %".950"
  %".952" = fmul double %"OMp_LHipSag_x", %"d_LThighUpLeg_y"
  %".953" = fadd double %"V_LHipSag_z", %".952"
  %".954" = fmul double %"S_LKneeSag", %".953"
  %"V_LKneeSag_x" = fsub double %".951", %".954"
  %".956" = fmul double %"OMp_LHipSag_x", %"d_LThighUpLeg_y"
  %".957" = fadd double %"V_LHipSag_z", %".956"
  %".958" = fmul double %"C_LKneeSag", %".957"
  %".959" = fadd double %"d_LLowLeg_z", %"d_LThighLowLeg_z"
  %".960" = fmul double %"OM_LHipSag_y", %".959"
  %".961" = fadd double %"V_LHipSag_x", %".960"
  %".962" = fmul double %"OMp_LHipSag_z", %"d_LThighUpLeg_y"
  %".963" = fsub double %".961", %".962"
  %".964" = fmul double %"S_LKneeSag", %".963"
  %"V_LKneeSag_z" = fadd double %".958", %".964"
  %".966" = fmul double %"OM_LKneeSag_y", %"d_LFootmot_z"
  %".967" = fadd double %"V_LKneeSag_x", %".966"
  %".968" = fmul double %"C_LAnkSag", %".967"
  %".969" = fmul double %"S_LAnkSag", %"V_LKneeSag_z"
  %"V_LAnkSag_x" = fsub double %".968", %".969"
  %".971" = fmul double %"C_LKneeSag", %"OMp_LHipSag_x"
  %".972" = fmul double %"OMp_LHipSag_z", %"S_LKneeSag"
  %"OMp_LKneeSag_x" = fsub double %".971", %".972"
  %".974" = fadd double %"d_LLowLeg_z", %"d_LThighLowLeg_z"
  %".975" = fmul double %"OMp_LHipSag_x", %".974"
  %"V_LKneeSag_y" = fsub double %"V_FB_R3_y", %".975"
  %".977" = fmul double %"OMp_LKneeSag_x", %"d_LFootmot_z"
  %"V_LAnkSag_y" = fsub double %"V_LKneeSag_y", %".977"
  %".979" = fmul double %"C_LAnkSag", %"V_LKneeSag_z"
  %".980" = fmul double %"OM_LKneeSag_y", %"d_LFootmot_z"
  %".981" = fadd double %"V_LKneeSag_x", %".980"
  %".982" = fmul double %"S_LAnkSag", %".981"
  %"V_LAnkSag_z" = fadd double %".979", %".982"
  %".984" = getelementptr inbounds double, double* %"qd", i64 11
  %"qd_LAnkSag" = load double, double* %".984"
  %"OM_LAnkSag_y" = fadd double %"OM_LKneeSag_y", %"qd_LAnkSag"
  %"WD_l_heel_x" = fmul double %"OM_LAnkSag_y", %"dpt_l_heel_z"
  %".988" = fmul double %"C_LKneeSag", %"OMp_LHipSag_z"
  %".989" = fmul double %"OMp_LHipSag_x", %"S_LKneeSag"
  %"OMp_LKneeSag_z" = fadd double %".988", %".989"
  %".991" = fmul double %"C_LAnkSag", %"OMp_LKneeSag_x"
  %".992" = fmul double %"OMp_LKneeSag_z", %"S_LAnkSag"
  %"OMp_LAnkSag_x" = fsub double %".991", %".992"
  %".994" = fmul double %"C_LAnkSag", %"OMp_LKneeSag_z"
  %".995" = fmul double %"OMp_LKneeSag_x", %"S_LAnkSag"
  %"OMp_LAnkSag_z" = fadd double %".994", %".995"
  %".997" = fmul double %"OMp_LAnkSag_z", %"dpt_l_heel_x"
  %".998" = fmul double %"OMp_LAnkSag_x", %"dpt_l_heel_z"
  %"WD_l_heel_y" = fsub double %".997", %".998"
  %".1000" = fsub double 0x8000000000000000, %"OM_LAnkSag_y"
  %"WD_l_heel_z" = fmul double %".1000", %"dpt_l_heel_x"
  %".1002" = fadd double %"V_LAnkSag_y", %"WD_l_heel_y"
  %".1003" = fmul double %"W_FB_R3_01", %".1002"
  %".1004" = fadd double %"V_LAnkSag_x", %"WD_l_heel_x"
  %".1005" = fmul double %"W_LAnkSag_00", %".1004"
  %".1006" = fadd double %".1003", %".1005"
  %".1007" = fadd double %"V_LAnkSag_z", %"WD_l_heel_z"
  %".1008" = fmul double %"W_LAnkSag_02", %".1007"
  %"V_0_10" = fadd double %".1006", %".1008"
  %".1010" = fadd double %"V_LAnkSag_y", %"WD_l_heel_y"
  %".1011" = fmul double %"W_FB_R3_11", %".1010"
  %".1012" = fadd double %"V_LAnkSag_x", %"WD_l_heel_x"
  %".1013" = fmul double %"W_LAnkSag_10", %".1012"
  %".1014" = fadd double %".1011", %".1013"
  %".1015" = fadd double %"V_LAnkSag_z", %"WD_l_heel_z"
  %".1016" = fmul double %"W_LAnkSag_12", %".1015"
  %"V_1_10" = fadd double %".1014", %".1016"
  %".1018" = fadd double %"V_LAnkSag_y", %"WD_l_heel_y"
  %".1019" = fmul double %"W_FB_R3_21", %".1018"
  %".1020" = fadd double %"V_LAnkSag_x", %"WD_l_heel_x"
  %".1021" = fmul double %"W_LAnkSag_20", %".1020"
  %".1022" = fadd double %".1019", %".1021"
  %".1023" = fadd double %"V_LAnkSag_z", %"WD_l_heel_z"
  %".1024" = fmul double %"W_LAnkSag_22", %".1023"
  %"V_2_10" = fadd double %".1022", %".1024"
  %".1026" = fmul double %"OM_LAnkSag_y", %"W_FB_R3_01"
  %".1027" = fmul double %"OMp_LAnkSag_x", %"W_LAnkSag_00"
  %".1028" = fadd double %".1026", %".1027"
  %".1029" = fmul double %"OMp_LAnkSag_z", %"W_LAnkSag_02"
  %"OM_0_10" = fadd double %".1028", %".1029"
  %".1031" = fmul double %"OM_LAnkSag_y", %"W_FB_R3_11"
  %".1032" = fmul double %"OMp_LAnkSag_x", %"W_LAnkSag_10"
  %".1033" = fadd double %".1031", %".1032"
  %".1034" = fmul double %"OMp_LAnkSag_z", %"W_LAnkSag_12"
  %"OM_1_10" = fadd double %".1033", %".1034"
  %".1036" = fmul double %"OM_LAnkSag_y", %"W_FB_R3_21"
  %".1037" = fmul double %"OMp_LAnkSag_x", %"W_LAnkSag_20"
  %".1038" = fadd double %".1036", %".1037"
  %".1039" = fmul double %"OMp_LAnkSag_z", %"W_LAnkSag_22"
  %"OM_2_10" = fadd double %".1038", %".1039"
  %".1041" = getelementptr inbounds double, double* %"params", i64 381
  %"dpt_l_ball_x" = load double, double* %".1041"
  %".1043" = fmul double %"W_LAnkSag_00", %"dpt_l_ball_x"
  %".1044" = fadd double %"P_LAnkSag_x", %".1043"
  %".1045" = getelementptr inbounds double, double* %"params", i64 383
  %"dpt_l_ball_z" = load double, double* %".1045"
  %".1047" = fmul double %"W_LAnkSag_02", %"dpt_l_ball_z"
  %"PT_l_ball_x" = fadd double %".1044", %".1047"
  %".1049" = fmul double %"W_LAnkSag_10", %"dpt_l_ball_x"
  %".1050" = fadd double %"P_LAnkSag_y", %".1049"
  %".1051" = fmul double %"W_LAnkSag_12", %"dpt_l_ball_z"
  %"PT_l_ball_y" = fadd double %".1050", %".1051"
  %".1053" = fmul double %"W_LAnkSag_20", %"dpt_l_ball_x"
  %".1054" = fadd double %"P_LAnkSag_z", %".1053"
  %".1055" = fmul double %"W_LAnkSag_22", %"dpt_l_ball_z"
  %"PT_l_ball_z" = fadd double %".1054", %".1055"
  %"WD_l_ball_x" = fmul double %"OM_LAnkSag_y", %"dpt_l_ball_z"
  %".1058" = fmul double %"OMp_LAnkSag_z", %"dpt_l_ball_x"
  %".1059" = fmul double %"OMp_LAnkSag_x", %"dpt_l_ball_z"
  %"WD_l_ball_y" = fsub double %".1058", %".1059"
  %".1061" = fsub double 0x8000000000000000, %"OM_LAnkSag_y"
  %"WD_l_ball_z" = fmul double %".1061", %"dpt_l_ball_x"
  %".1063" = fadd double %"V_LAnkSag_y", %"WD_l_ball_y"
  %".1064" = fmul double %"W_FB_R3_01", %".1063"
  %".1065" = fadd double %"V_LAnkSag_x", %"WD_l_ball_x"
  %".1066" = fmul double %"W_LAnkSag_00", %".1065"
  %".1067" = fadd double %".1064", %".1066"
  %".1068" = fadd double %"V_LAnkSag_z", %"WD_l_ball_z"
  %".1069" = fmul double %"W_LAnkSag_02", %".1068"
  %"V_0_11" = fadd double %".1067", %".1069"
  %".1071" = fadd double %"V_LAnkSag_y", %"WD_l_ball_y"
  %".1072" = fmul double %"W_FB_R3_11", %".1071"
  %".1073" = fadd double %"V_LAnkSag_x", %"WD_l_ball_x"
  %".1074" = fmul double %"W_LAnkSag_10", %".1073"
  %".1075" = fadd double %".1072", %".1074"
  %".1076" = fadd double %"V_LAnkSag_z", %"WD_l_ball_z"
  %".1077" = fmul double %"W_LAnkSag_12", %".1076"
  %"V_1_11" = fadd double %".1075", %".1077"
  %".1079" = fadd double %"V_LAnkSag_y", %"WD_l_ball_y"
  %".1080" = fmul double %"W_FB_R3_21", %".1079"
  %".1081" = fadd double %"V_LAnkSag_x", %"WD_l_ball_x"
  %".1082" = fmul double %"W_LAnkSag_20", %".1081"
  %".1083" = fadd double %".1080", %".1082"
  %".1084" = fadd double %"V_LAnkSag_z", %"WD_l_ball_z"
  %".1085" = fmul double %"W_LAnkSag_22", %".1084"
  %"V_2_11" = fadd double %".1083", %".1085"
  %".1087" = fmul double %"OM_LAnkSag_y", %"W_FB_R3_01"
  %".1088" = fmul double %"OMp_LAnkSag_x", %"W_LAnkSag_00"
  %".1089" = fadd double %".1087", %".1088"
  %".1090" = fmul double %"OMp_LAnkSag_z", %"W_LAnkSag_02"
  %"OM_0_11" = fadd double %".1089", %".1090"
  %".1092" = fmul double %"OM_LAnkSag_y", %"W_FB_R3_11"
  %".1093" = fmul double %"OMp_LAnkSag_x", %"W_LAnkSag_10"
  %".1094" = fadd double %".1092", %".1093"
  %".1095" = fmul double %"OMp_LAnkSag_z", %"W_LAnkSag_12"
  %"OM_1_11" = fadd double %".1094", %".1095"
  %".1097" = fmul double %"OM_LAnkSag_y", %"W_FB_R3_21"
  %".1098" = fmul double %"OMp_LAnkSag_x", %"W_LAnkSag_20"
  %".1099" = fadd double %".1097", %".1098"
  %".1100" = fmul double %"OMp_LAnkSag_z", %"W_LAnkSag_22"
  %"OM_2_11" = fadd double %".1099", %".1100"
  %".1102" = getelementptr inbounds double, double* %"params", i64 385
  %"dpt_l_sole_front_left_y" = load double, double* %".1102"
  %".1104" = fmul double %"W_FB_R3_01", %"dpt_l_sole_front_left_y"
  %".1105" = fadd double %"P_LAnkSag_x", %".1104"
  %".1106" = getelementptr inbounds double, double* %"params", i64 384
  %"dpt_l_sole_front_left_x" = load double, double* %".1106"
  %".1108" = fmul double %"W_LAnkSag_00", %"dpt_l_sole_front_left_x"
  %".1109" = fadd double %".1105", %".1108"
  %".1110" = getelementptr inbounds double, double* %"params", i64 386
  %"dpt_l_sole_front_left_z" = load double, double* %".1110"
  %".1112" = fmul double %"W_LAnkSag_02", %"dpt_l_sole_front_left_z"
  %"PT_l_sole_front_left_x" = fadd double %".1109", %".1112"
  %".1114" = fmul double %"W_FB_R3_11", %"dpt_l_sole_front_left_y"
  %".1115" = fadd double %"P_LAnkSag_y", %".1114"
  %".1116" = fmul double %"W_LAnkSag_10", %"dpt_l_sole_front_left_x"
  %".1117" = fadd double %".1115", %".1116"
  %".1118" = fmul double %"W_LAnkSag_12", %"dpt_l_sole_front_left_z"
  %"PT_l_sole_front_left_y" = fadd double %".1117", %".1118"
  %".1120" = fmul double %"W_FB_R3_21", %"dpt_l_sole_front_left_y"
  %".1121" = fadd double %"P_LAnkSag_z", %".1120"
  %".1122" = fmul double %"W_LAnkSag_20", %"dpt_l_sole_front_left_x"
  %".1123" = fadd double %".1121", %".1122"
  %".1124" = fmul double %"W_LAnkSag_22", %"dpt_l_sole_front_left_z"
  %"PT_l_sole_front_left_z" = fadd double %".1123", %".1124"
  %".1126" = fmul double %"OM_LAnkSag_y", %"dpt_l_sole_front_left_z"
  %".1127" = fmul double %"OMp_LAnkSag_z", %"dpt_l_sole_front_left_y"
  %"WD_l_sole_front_left_x" = fsub double %".1126", %".1127"
  %".1129" = fmul double %"OMp_LAnkSag_z", %"dpt_l_sole_front_left_x"
  %".1130" = fmul double %"OMp_LAnkSag_x", %"dpt_l_sole_front_left_z"
  %"WD_l_sole_front_left_y" = fsub double %".1129", %".1130"
  %".1132" = fmul double %"OMp_LAnkSag_x", %"dpt_l_sole_front_left_y"
  %".1133" = fmul double %"OM_LAnkSag_y", %"dpt_l_sole_front_left_x"
  %"WD_l_sole_front_left_z" = fsub double %".1132", %".1133"
  %".1135" = fadd double %"V_LAnkSag_y", %"WD_l_sole_front_left_y"
  %".1136" = fmul double %"W_FB_R3_01", %".1135"
  %".1137" = fadd double %"V_LAnkSag_x", %"WD_l_sole_front_left_x"
  %".1138" = fmul double %"W_LAnkSag_00", %".1137"
  %".1139" = fadd double %".1136", %".1138"
  %".1140" = fadd double %"V_LAnkSag_z", %"WD_l_sole_front_left_z"
  %".1141" = fmul double %"W_LAnkSag_02", %".1140"
  %"V_0_12" = fadd double %".1139", %".1141"
  %".1143" = fadd double %"V_LAnkSag_y", %"WD_l_sole_front_left_y"
  %".1144" = fmul double %"W_FB_R3_11", %".1143"
  %".1145" = fadd double %"V_LAnkSag_x", %"WD_l_sole_front_left_x"
  %".1146" = fmul double %"W_LAnkSag_10", %".1145"
  %".1147" = fadd double %".1144", %".1146"
  %".1148" = fadd double %"V_LAnkSag_z", %"WD_l_sole_front_left_z"
  %".1149" = fmul double %"W_LAnkSag_12", %".1148"
  %"V_1_12" = fadd double %".1147", %".1149"
  %".1151" = fadd double %"V_LAnkSag_y", %"WD_l_sole_front_left_y"
  %".1152" = fmul double %"W_FB_R3_21", %".1151"
  %".1153" = fadd double %"V_LAnkSag_x", %"WD_l_sole_front_left_x"
  %".1154" = fmul double %"W_LAnkSag_20", %".1153"
  %".1155" = fadd double %".1152", %".1154"
  %".1156" = fadd double %"V_LAnkSag_z", %"WD_l_sole_front_left_z"
  %".1157" = fmul double %"W_LAnkSag_22", %".1156"
  %"V_2_12" = fadd double %".1155", %".1157"
  %".1159" = fmul double %"OM_LAnkSag_y", %"W_FB_R3_01"
  %".1160" = fmul double %"OMp_LAnkSag_x", %"W_LAnkSag_00"
  %".1161" = fadd double %".1159", %".1160"
  %".1162" = fmul double %"OMp_LAnkSag_z", %"W_LAnkSag_02"
  %"OM_0_12" = fadd double %".1161", %".1162"
  %".1164" = fmul double %"OM_LAnkSag_y", %"W_FB_R3_11"
  %".1165" = fmul double %"OMp_LAnkSag_x", %"W_LAnkSag_10"
  %".1166" = fadd double %".1164", %".1165"
  %".1167" = fmul double %"OMp_LAnkSag_z", %"W_LAnkSag_12"
  %"OM_1_12" = fadd double %".1166", %".1167"
  %".1169" = fmul double %"OM_LAnkSag_y", %"W_FB_R3_21"
  %".1170" = fmul double %"OMp_LAnkSag_x", %"W_LAnkSag_20"
  %".1171" = fadd double %".1169", %".1170"
  %".1172" = fmul double %"OMp_LAnkSag_z", %"W_LAnkSag_22"
  %"OM_2_12" = fadd double %".1171", %".1172"
  %".1174" = getelementptr inbounds double, double* %"params", i64 388
  %"dpt_l_sole_front_right_y" = load double, double* %".1174"
  %".1176" = fmul double %"W_FB_R3_01", %"dpt_l_sole_front_right_y"
  %".1177" = fadd double %"P_LAnkSag_x", %".1176"
  %".1178" = getelementptr inbounds double, double* %"params", i64 387
  %"dpt_l_sole_front_right_x" = load double, double* %".1178"
  %".1180" = fmul double %"W_LAnkSag_00", %"dpt_l_sole_front_right_x"
  %".1181" = fadd double %".1177", %".1180"
  %".1182" = getelementptr inbounds double, double* %"params", i64 389
  %"dpt_l_sole_front_right_z" = load double, double* %".1182"
  %".1184" = fmul double %"W_LAnkSag_02", %"dpt_l_sole_front_right_z"
  %"PT_l_sole_front_right_x" = fadd double %".1181", %".1184"
  %".1186" = fmul double %"W_FB_R3_11", %"dpt_l_sole_front_right_y"
  %".1187" = fadd double %"P_LAnkSag_y", %".1186"
  %".1188" = fmul double %"W_LAnkSag_10", %"dpt_l_sole_front_right_x"
  %".1189" = fadd double %".1187", %".1188"
  %".1190" = fmul double %"W_LAnkSag_12", %"dpt_l_sole_front_right_z"
  %"PT_l_sole_front_right_y" = fadd double %".1189", %".1190"
  %".1192" = fmul double %"W_FB_R3_21", %"dpt_l_sole_front_right_y"
  %".1193" = fadd double %"P_LAnkSag_z", %".1192"
  %".1194" = fmul double %"W_LAnkSag_20", %"dpt_l_sole_front_right_x"
  %".1195" = fadd double %".1193", %".1194"
  %".1196" = fmul double %"W_LAnkSag_22", %"dpt_l_sole_front_right_z"
  %"PT_l_sole_front_right_z" = fadd double %".1195", %".1196"
  %".1198" = fmul double %"OM_LAnkSag_y", %"dpt_l_sole_front_right_z"
  %".1199" = fmul double %"OMp_LAnkSag_z", %"dpt_l_sole_front_right_y"
  %"WD_l_sole_front_right_x" = fsub double %".1198", %".1199"
  %".1201" = fmul double %"OMp_LAnkSag_z", %"dpt_l_sole_front_right_x"
  %".1202" = fmul double %"OMp_LAnkSag_x", %"dpt_l_sole_front_right_z"
  %"WD_l_sole_front_right_y" = fsub double %".1201", %".1202"
  %".1204" = fmul double %"OMp_LAnkSag_x", %"dpt_l_sole_front_right_y"
  %".1205" = fmul double %"OM_LAnkSag_y", %"dpt_l_sole_front_right_x"
  %"WD_l_sole_front_right_z" = fsub double %".1204", %".1205"
  %".1207" = fadd double %"V_LAnkSag_y", %"WD_l_sole_front_right_y"
  %".1208" = fmul double %"W_FB_R3_01", %".1207"
  %".1209" = fadd double %"V_LAnkSag_x", %"WD_l_sole_front_right_x"
  %".1210" = fmul double %"W_LAnkSag_00", %".1209"
  %".1211" = fadd double %".1208", %".1210"
  %".1212" = fadd double %"V_LAnkSag_z", %"WD_l_sole_front_right_z"
  %".1213" = fmul double %"W_LAnkSag_02", %".1212"
  %"V_0_13" = fadd double %".1211", %".1213"
  %".1215" = fadd double %"V_LAnkSag_y", %"WD_l_sole_front_right_y"
  %".1216" = fmul double %"W_FB_R3_11", %".1215"
  %".1217" = fadd double %"V_LAnkSag_x", %"WD_l_sole_front_right_x"
  %".1218" = fmul double %"W_LAnkSag_10", %".1217"
  %".1219" = fadd double %".1216", %".1218"
  %".1220" = fadd double %"V_LAnkSag_z", %"WD_l_sole_front_right_z"
  %".1221" = fmul double %"W_LAnkSag_12", %".1220"
  %"V_1_13" = fadd double %".1219", %".1221"
  %".1223" = fadd double %"V_LAnkSag_y", %"WD_l_sole_front_right_y"
  %".1224" = fmul double %"W_FB_R3_21", %".1223"
  %".1225" = fadd double %"V_LAnkSag_x", %"WD_l_sole_front_right_x"
  %".1226" = fmul double %"W_LAnkSag_20", %".1225"
  %".1227" = fadd double %".1224", %".1226"
  %".1228" = fadd double %"V_LAnkSag_z", %"WD_l_sole_front_right_z"
  %".1229" = fmul double %"W_LAnkSag_22", %".1228"
  %"V_2_13" = fadd double %".1227", %".1229"
  %".1231" = fmul double %"OM_LAnkSag_y", %"W_FB_R3_01"
  %".1232" = fmul double %"OMp_LAnkSag_x", %"W_LAnkSag_00"
  %".1233" = fadd double %".1231", %".1232"
  %".1234" = fmul double %"OMp_LAnkSag_z", %"W_LAnkSag_02"
  %"OM_0_13" = fadd double %".1233", %".1234"
  %".1236" = fmul double %"OM_LAnkSag_y", %"W_FB_R3_11"
  %".1237" = fmul double %"OMp_LAnkSag_x", %"W_LAnkSag_10"
  %".1238" = fadd double %".1236", %".1237"
  %".1239" = fmul double %"OMp_LAnkSag_z", %"W_LAnkSag_12"
  %"OM_1_13" = fadd double %".1238", %".1239"
  %".1241" = fmul double %"OM_LAnkSag_y", %"W_FB_R3_21"
  %".1242" = fmul double %"OMp_LAnkSag_x", %"W_LAnkSag_20"
  %".1243" = fadd double %".1241", %".1242"
  %".1244" = fmul double %"OMp_LAnkSag_z", %"W_LAnkSag_22"
  %"OM_2_13" = fadd double %".1243", %".1244"
  %".1246" = getelementptr inbounds double, double* %"params", i64 391
  %"dpt_l_sole_back_left_y" = load double, double* %".1246"
  %".1248" = fmul double %"W_FB_R3_01", %"dpt_l_sole_back_left_y"
  %".1249" = fadd double %"P_LAnkSag_x", %".1248"
  %".1250" = getelementptr inbounds double, double* %"params", i64 390
  %"dpt_l_sole_back_left_x" = load double, double* %".1250"
  %".1252" = fmul double %"W_LAnkSag_00", %"dpt_l_sole_back_left_x"
  %".1253" = fadd double %".1249", %".1252"
  %".1254" = getelementptr inbounds double, double* %"params", i64 392
  %"dpt_l_sole_back_left_z" = load double, double* %".1254"
  %".1256" = fmul double %"W_LAnkSag_02", %"dpt_l_sole_back_left_z"
  %"PT_l_sole_back_left_x" = fadd double %".1253", %".1256"
  %".1258" = fmul double %"W_FB_R3_11", %"dpt_l_sole_back_left_y"
  %".1259" = fadd double %"P_LAnkSag_y", %".1258"
  %".1260" = fmul double %"W_LAnkSag_10", %"dpt_l_sole_back_left_x"
  %".1261" = fadd double %".1259", %".1260"
  %".1262" = fmul double %"W_LAnkSag_12", %"dpt_l_sole_back_left_z"
  %"PT_l_sole_back_left_y" = fadd double %".1261", %".1262"
  %".1264" = fmul double %"W_FB_R3_21", %"dpt_l_sole_back_left_y"
  %".1265" = fadd double %"P_LAnkSag_z", %".1264"
  %".1266" = fmul double %"W_LAnkSag_20", %"dpt_l_sole_back_left_x"
  %".1267" = fadd double %".1265", %".1266"
  %".1268" = fmul double %"W_LAnkSag_22", %"dpt_l_sole_back_left_z"
  %"PT_l_sole_back_left_z" = fadd double %".1267", %".1268"
  %".1270" = fmul double %"OM_LAnkSag_y", %"dpt_l_sole_back_left_z"
  %".1271" = fmul double %"OMp_LAnkSag_z", %"dpt_l_sole_back_left_y"
  %"WD_l_sole_back_left_x" = fsub double %".1270", %".1271"
  %".1273" = fmul double %"OMp_LAnkSag_z", %"dpt_l_sole_back_left_x"
  %".1274" = fmul double %"OMp_LAnkSag_x", %"dpt_l_sole_back_left_z"
  %"WD_l_sole_back_left_y" = fsub double %".1273", %".1274"
  %".1276" = fmul double %"OMp_LAnkSag_x", %"dpt_l_sole_back_left_y"
  %".1277" = fmul double %"OM_LAnkSag_y", %"dpt_l_sole_back_left_x"
  %"WD_l_sole_back_left_z" = fsub double %".1276", %".1277"
  %".1279" = fadd double %"V_LAnkSag_y", %"WD_l_sole_back_left_y"
  %".1280" = fmul double %"W_FB_R3_01", %".1279"
  %".1281" = fadd double %"V_LAnkSag_x", %"WD_l_sole_back_left_x"
  %".1282" = fmul double %"W_LAnkSag_00", %".1281"
  %".1283" = fadd double %".1280", %".1282"
  %".1284" = fadd double %"V_LAnkSag_z", %"WD_l_sole_back_left_z"
  %".1285" = fmul double %"W_LAnkSag_02", %".1284"
  %"V_0_14" = fadd double %".1283", %".1285"
  %".1287" = fadd double %"V_LAnkSag_y", %"WD_l_sole_back_left_y"
  %".1288" = fmul double %"W_FB_R3_11", %".1287"
  %".1289" = fadd double %"V_LAnkSag_x", %"WD_l_sole_back_left_x"
  %".1290" = fmul double %"W_LAnkSag_10", %".1289"
  %".1291" = fadd double %".1288", %".1290"
  %".1292" = fadd double %"V_LAnkSag_z", %"WD_l_sole_back_left_z"
  %".1293" = fmul double %"W_LAnkSag_12", %".1292"
  %"V_1_14" = fadd double %".1291", %".1293"
  %".1295" = fadd double %"V_LAnkSag_y", %"WD_l_sole_back_left_y"
  %".1296" = fmul double %"W_FB_R3_21", %".1295"
  %".1297" = fadd double %"V_LAnkSag_x", %"WD_l_sole_back_left_x"
  %".1298" = fmul double %"W_LAnkSag_20", %".1297"
  %".1299" = fadd double %".1296", %".1298"
  %".1300" = fadd double %"V_LAnkSag_z", %"WD_l_sole_back_left_z"
  %".1301" = fmul double %"W_LAnkSag_22", %".1300"
  %"V_2_14" = fadd double %".1299", %".1301"
  %".1303" = fmul double %"OM_LAnkSag_y", %"W_FB_R3_01"
  %".1304" = fmul double %"OMp_LAnkSag_x", %"W_LAnkSag_00"
  %".1305" = fadd double %".1303", %".1304"
  %".1306" = fmul double %"OMp_LAnkSag_z", %"W_LAnkSag_02"
  %"OM_0_14" = fadd double %".1305", %".1306"
  %".1308" = fmul double %"OM_LAnkSag_y", %"W_FB_R3_11"
  %".1309" = fmul double %"OMp_LAnkSag_x", %"W_LAnkSag_10"
  %".1310" = fadd double %".1308", %".1309"
  %".1311" = fmul double %"OMp_LAnkSag_z", %"W_LAnkSag_12"
  %"OM_1_14" = fadd double %".1310", %".1311"
  %".1313" = fmul double %"OM_LAnkSag_y", %"W_FB_R3_21"
  %".1314" = fmul double %"OMp_LAnkSag_x", %"W_LAnkSag_20"
  %".1315" = fadd double %".1313", %".1314"
  %".1316" = fmul double %"OMp_LAnkSag_z", %"W_LAnkSag_22"
  %"OM_2_14" = fadd double %".1315", %".1316"
  %".1318" = getelementptr inbounds double, double* %"params", i64 394
  %"dpt_l_sole_back_right_y" = load double, double* %".1318"
  %".1320" = fmul double %"W_FB_R3_01", %"dpt_l_sole_back_right_y"
  %".1321" = fadd double %"P_LAnkSag_x", %".1320"
  %".1322" = getelementptr inbounds double, double* %"params", i64 393
  %"dpt_l_sole_back_right_x" = load double, double* %".1322"
  %".1324" = fmul double %"W_LAnkSag_00", %"dpt_l_sole_back_right_x"
  %".1325" = fadd double %".1321", %".1324"
  %".1326" = getelementptr inbounds double, double* %"params", i64 395
  %"dpt_l_sole_back_right_z" = load double, double* %".1326"
  %".1328" = fmul double %"W_LAnkSag_02", %"dpt_l_sole_back_right_z"
  %"PT_l_sole_back_right_x" = fadd double %".1325", %".1328"
  %".1330" = fmul double %"W_FB_R3_11", %"dpt_l_sole_back_right_y"
  %".1331" = fadd double %"P_LAnkSag_y", %".1330"
  %".1332" = fmul double %"W_LAnkSag_10", %"dpt_l_sole_back_right_x"
  %".1333" = fadd double %".1331", %".1332"
  %".1334" = fmul double %"W_LAnkSag_12", %"dpt_l_sole_back_right_z"
  %"PT_l_sole_back_right_y" = fadd double %".1333", %".1334"
  %".1336" = fmul double %"W_FB_R3_21", %"dpt_l_sole_back_right_y"
  %".1337" = fadd double %"P_LAnkSag_z", %".1336"
  %".1338" = fmul double %"W_LAnkSag_20", %"dpt_l_sole_back_right_x"
  %".1339" = fadd double %".1337", %".1338"
  %".1340" = fmul double %"W_LAnkSag_22", %"dpt_l_sole_back_right_z"
  %"PT_l_sole_back_right_z" = fadd double %".1339", %".1340"
  %".1342" = fmul double %"OM_LAnkSag_y", %"dpt_l_sole_back_right_z"
  %".1343" = fmul double %"OMp_LAnkSag_z", %"dpt_l_sole_back_right_y"
  %"WD_l_sole_back_right_x" = fsub double %".1342", %".1343"
  %".1345" = fmul double %"OMp_LAnkSag_z", %"dpt_l_sole_back_right_x"
  %".1346" = fmul double %"OMp_LAnkSag_x", %"dpt_l_sole_back_right_z"
  %"WD_l_sole_back_right_y" = fsub double %".1345", %".1346"
  %".1348" = fmul double %"OMp_LAnkSag_x", %"dpt_l_sole_back_right_y"
  %".1349" = fmul double %"OM_LAnkSag_y", %"dpt_l_sole_back_right_x"
  %"WD_l_sole_back_right_z" = fsub double %".1348", %".1349"
  %".1351" = fadd double %"V_LAnkSag_y", %"WD_l_sole_back_right_y"
  %".1352" = fmul double %"W_FB_R3_01", %".1351"
  %".1353" = fadd double %"V_LAnkSag_x", %"WD_l_sole_back_right_x"
  %".1354" = fmul double %"W_LAnkSag_00", %".1353"
  %".1355" = fadd double %".1352", %".1354"
  %".1356" = fadd double %"V_LAnkSag_z", %"WD_l_sole_back_right_z"
  %".1357" = fmul double %"W_LAnkSag_02", %".1356"
  %"V_0_15" = fadd double %".1355", %".1357"
  %".1359" = fadd double %"V_LAnkSag_y", %"WD_l_sole_back_right_y"
  %".1360" = fmul double %"W_FB_R3_11", %".1359"
  %".1361" = fadd double %"V_LAnkSag_x", %"WD_l_sole_back_right_x"
  %".1362" = fmul double %"W_LAnkSag_10", %".1361"
  %".1363" = fadd double %".1360", %".1362"
  %".1364" = fadd double %"V_LAnkSag_z", %"WD_l_sole_back_right_z"
  %".1365" = fmul double %"W_LAnkSag_12", %".1364"
  %"V_1_15" = fadd double %".1363", %".1365"
  %".1367" = fadd double %"V_LAnkSag_y", %"WD_l_sole_back_right_y"
  %".1368" = fmul double %"W_FB_R3_21", %".1367"
  %".1369" = fadd double %"V_LAnkSag_x", %"WD_l_sole_back_right_x"
  %".1370" = fmul double %"W_LAnkSag_20", %".1369"
  %".1371" = fadd double %".1368", %".1370"
  %".1372" = fadd double %"V_LAnkSag_z", %"WD_l_sole_back_right_z"
  %".1373" = fmul double %"W_LAnkSag_22", %".1372"
  %"V_2_15" = fadd double %".1371", %".1373"
  %".1375" = fmul double %"OM_LAnkSag_y", %"W_FB_R3_01"
  %".1376" = fmul double %"OMp_LAnkSag_x", %"W_LAnkSag_00"
  %".1377" = fadd double %".1375", %".1376"
  %".1378" = fmul double %"OMp_LAnkSag_z", %"W_LAnkSag_02"
  %"OM_0_15" = fadd double %".1377", %".1378"
  %".1380" = fmul double %"OM_LAnkSag_y", %"W_FB_R3_11"
  %".1381" = fmul double %"OMp_LAnkSag_x", %"W_LAnkSag_10"
  %".1382" = fadd double %".1380", %".1381"
  %".1383" = fmul double %"OMp_LAnkSag_z", %"W_LAnkSag_12"
  %"OM_1_15" = fadd double %".1382", %".1383"
  %".1385" = fmul double %"OM_LAnkSag_y", %"W_FB_R3_21"
  %".1386" = fmul double %"OMp_LAnkSag_x", %"W_LAnkSag_20"
  %".1387" = fadd double %".1385", %".1386"
  %".1388" = fmul double %"OMp_LAnkSag_z", %"W_LAnkSag_22"
  %"OM_2_15" = fadd double %".1387", %".1388"
  %".1390" = getelementptr inbounds double, double* %"params", i64 398
  %"dpt_l_sole_z" = load double, double* %".1390"
  %".1392" = fmul double %"W_LAnkSag_02", %"dpt_l_sole_z"
  %"PT_l_sole_x" = fadd double %"P_LAnkSag_x", %".1392"
  %".1394" = fmul double %"W_LAnkSag_12", %"dpt_l_sole_z"
  %"PT_l_sole_y" = fadd double %"P_LAnkSag_y", %".1394"
  %".1396" = fmul double %"W_LAnkSag_22", %"dpt_l_sole_z"
  %"PT_l_sole_z" = fadd double %"P_LAnkSag_z", %".1396"
  %"WD_l_sole_x" = fmul double %"OM_LAnkSag_y", %"dpt_l_sole_z"
  %".1399" = fsub double 0x8000000000000000, %"OMp_LAnkSag_x"
  %"WD_l_sole_y" = fmul double %".1399", %"dpt_l_sole_z"
  %".1401" = fmul double %"V_LAnkSag_z", %"W_LAnkSag_02"
  %".1402" = fadd double %"V_LAnkSag_y", %"WD_l_sole_y"
  %".1403" = fmul double %"W_FB_R3_01", %".1402"
  %".1404" = fadd double %".1401", %".1403"
  %".1405" = fadd double %"V_LAnkSag_x", %"WD_l_sole_x"
  %".1406" = fmul double %"W_LAnkSag_00", %".1405"
  %"V_0_16" = fadd double %".1404", %".1406"
  %".1408" = fmul double %"V_LAnkSag_z", %"W_LAnkSag_12"
  %".1409" = fadd double %"V_LAnkSag_y", %"WD_l_sole_y"
  %".1410" = fmul double %"W_FB_R3_11", %".1409"
  %".1411" = fadd double %".1408", %".1410"
  %".1412" = fadd double %"V_LAnkSag_x", %"WD_l_sole_x"
  %".1413" = fmul double %"W_LAnkSag_10", %".1412"
  %"V_1_16" = fadd double %".1411", %".1413"
  %".1415" = fmul double %"V_LAnkSag_z", %"W_LAnkSag_22"
  %".1416" = fadd double %"V_LAnkSag_y", %"WD_l_sole_y"
  %".1417" = fmul double %"W_FB_R3_21", %".1416"
  %".1418" = fadd double %".1415", %".1417"
  %".1419" = fadd double %"V_LAnkSag_x", %"WD_l_sole_x"
  %".1420" = fmul double %"W_LAnkSag_20", %".1419"
  %"V_2_16" = fadd double %".1418", %".1420"
  %".1422" = fmul double %"OM_LAnkSag_y", %"W_FB_R3_01"
  %".1423" = fmul double %"OMp_LAnkSag_x", %"W_LAnkSag_00"
  %".1424" = fadd double %".1422", %".1423"
  %".1425" = fmul double %"OMp_LAnkSag_z", %"W_LAnkSag_02"
  %"OM_0_16" = fadd double %".1424", %".1425"
  %".1427" = fmul double %"OM_LAnkSag_y", %"W_FB_R3_11"
  %".1428" = fmul double %"OMp_LAnkSag_x", %"W_LAnkSag_10"
  %".1429" = fadd double %".1427", %".1428"
  %".1430" = fmul double %"OMp_LAnkSag_z", %"W_LAnkSag_12"
  %"OM_1_16" = fadd double %".1429", %".1430"
  %".1432" = fmul double %"OM_LAnkSag_y", %"W_FB_R3_21"
  %".1433" = fmul double %"OMp_LAnkSag_x", %"W_LAnkSag_20"
  %".1434" = fadd double %".1432", %".1433"
  %".1435" = fmul double %"OMp_LAnkSag_z", %"W_LAnkSag_22"
  %"OM_2_16" = fadd double %".1434", %".1435"
  %".1437" = getelementptr inbounds double, double* %"params", i64 401
  %"dpt_l_leg_ft_z" = load double, double* %".1437"
  %".1439" = fmul double %"W_LAnkSag_02", %"dpt_l_leg_ft_z"
  %"PT_l_leg_ft_x" = fadd double %"P_LAnkSag_x", %".1439"
  %".1441" = fmul double %"W_LAnkSag_12", %"dpt_l_leg_ft_z"
  %"PT_l_leg_ft_y" = fadd double %"P_LAnkSag_y", %".1441"
  %".1443" = fmul double %"W_LAnkSag_22", %"dpt_l_leg_ft_z"
  %"PT_l_leg_ft_z" = fadd double %"P_LAnkSag_z", %".1443"
  %"WD_l_leg_ft_x" = fmul double %"OM_LAnkSag_y", %"dpt_l_leg_ft_z"
  %".1446" = fsub double 0x8000000000000000, %"OMp_LAnkSag_x"
  %"WD_l_leg_ft_y" = fmul double %".1446", %"dpt_l_leg_ft_z"
  %".1448" = fmul double %"V_LAnkSag_z", %"W_LAnkSag_02"
  %".1449" = fadd double %"V_LAnkSag_y", %"WD_l_leg_ft_y"
  %".1450" = fmul double %"W_FB_R3_01", %".1449"
  %".1451" = fadd double %".1448", %".1450"
  %".1452" = fadd double %"V_LAnkSag_x", %"WD_l_leg_ft_x"
  %".1453" = fmul double %"W_LAnkSag_00", %".1452"
  %"V_0_17" = fadd double %".1451", %".1453"
  %".1455" = fmul double %"V_LAnkSag_z", %"W_LAnkSag_12"
  %".1456" = fadd double %"V_LAnkSag_y", %"WD_l_leg_ft_y"
  %".1457" = fmul double %"W_FB_R3_11", %".1456"
  %".1458" = fadd double %".1455", %".1457"
  %".1459" = fadd double %"V_LAnkSag_x", %"WD_l_leg_ft_x"
  %".1460" = fmul double %"W_LAnkSag_10", %".1459"
  %"V_1_17" = fadd double %".1458", %".1460"
  %".1462" = fmul double %"V_LAnkSag_z", %"W_LAnkSag_22"
  %".1463" = fadd double %"V_LAnkSag_y", %"WD_l_leg_ft_y"
  %".1464" = fmul double %"W_FB_R3_21", %".1463"
  %".1465" = fadd double %".1462", %".1464"
  %".1466" = fadd double %"V_LAnkSag_x", %"WD_l_leg_ft_x"
  %".1467" = fmul double %"W_LAnkSag_20", %".1466"
  %"V_2_17" = fadd double %".1465", %".1467"
  %".1469" = fmul double %"OM_LAnkSag_y", %"W_FB_R3_01"
  %".1470" = fmul double %"OMp_LAnkSag_x", %"W_LAnkSag_00"
  %".1471" = fadd double %".1469", %".1470"
  %".1472" = fmul double %"OMp_LAnkSag_z", %"W_LAnkSag_02"
  %"OM_0_17" = fadd double %".1471", %".1472"
  %".1474" = fmul double %"OM_LAnkSag_y", %"W_FB_R3_11"
  %".1475" = fmul double %"OMp_LAnkSag_x", %"W_LAnkSag_10"
  %".1476" = fadd double %".1474", %".1475"
  %".1477" = fmul double %"OMp_LAnkSag_z", %"W_LAnkSag_12"
  %"OM_1_17" = fadd double %".1476", %".1477"
  %".1479" = fmul double %"OM_LAnkSag_y", %"W_FB_R3_21"
  %".1480" = fmul double %"OMp_LAnkSag_x", %"W_LAnkSag_20"
  %".1481" = fadd double %".1479", %".1480"
  %".1482" = fmul double %"OMp_LAnkSag_z", %"W_LAnkSag_22"
  %"OM_2_17" = fadd double %".1481", %".1482"
  %".1484" = fmul double %"V_LAnkSag_x", %"W_LAnkSag_00"
  %".1485" = fmul double %"V_LAnkSag_y", %"W_FB_R3_01"
  %".1486" = fadd double %".1484", %".1485"
  %".1487" = fmul double %"V_LAnkSag_z", %"W_LAnkSag_02"
  %"V_0_18" = fadd double %".1486", %".1487"
  %".1489" = fmul double %"V_LAnkSag_x", %"W_LAnkSag_10"
  %".1490" = fmul double %"V_LAnkSag_y", %"W_FB_R3_11"
  %".1491" = fadd double %".1489", %".1490"
  %".1492" = fmul double %"V_LAnkSag_z", %"W_LAnkSag_12"
  %"V_1_18" = fadd double %".1491", %".1492"
  %".1494" = fmul double %"V_LAnkSag_x", %"W_LAnkSag_20"
  %".1495" = fmul double %"V_LAnkSag_y", %"W_FB_R3_21"
  %".1496" = fadd double %".1494", %".1495"
  %".1497" = fmul double %"V_LAnkSag_z", %"W_LAnkSag_22"
  %"V_2_18" = fadd double %".1496", %".1497"
  %".1499" = fmul double %"OM_LAnkSag_y", %"W_FB_R3_01"
  %".1500" = fmul double %"OMp_LAnkSag_x", %"W_LAnkSag_00"
  %".1501" = fadd double %".1499", %".1500"
  %".1502" = fmul double %"OMp_LAnkSag_z", %"W_LAnkSag_02"
  %"OM_0_18" = fadd double %".1501", %".1502"
  %".1504" = fmul double %"OM_LAnkSag_y", %"W_FB_R3_11"
  %".1505" = fmul double %"OMp_LAnkSag_x", %"W_LAnkSag_10"
  %".1506" = fadd double %".1504", %".1505"
  %".1507" = fmul double %"OMp_LAnkSag_z", %"W_LAnkSag_12"
  %"OM_1_18" = fadd double %".1506", %".1507"
  %".1509" = fmul double %"OM_LAnkSag_y", %"W_FB_R3_21"
  %".1510" = fmul double %"OMp_LAnkSag_x", %"W_LAnkSag_20"
  %".1511" = fadd double %".1509", %".1510"
  %".1512" = fmul double %"OMp_LAnkSag_z", %"W_LAnkSag_22"
  %"OM_2_18" = fadd double %".1511", %".1512"
  %".1514" = fmul double %"W_FB_R3_01", %"d_RThighUpLeg_y"
  %"PT_r_hip_x" = fadd double %"P_RHipSag_x", %".1514"
  %".1516" = fmul double %"W_FB_R3_11", %"d_RThighUpLeg_y"
  %"PT_r_hip_y" = fadd double %"P_RHipSag_y", %".1516"
  %".1518" = fmul double %"W_FB_R3_21", %"d_RThighUpLeg_y"
  %"PT_r_hip_z" = fadd double %"P_RHipSag_z", %".1518"
  %".1520" = fsub double 0x8000000000000000, %"OMp_RHipSag_z"
  %"WD_r_hip_x" = fmul double %".1520", %"d_RThighUpLeg_y"
  %"WD_r_hip_z" = fmul double %"OMp_RHipSag_x", %"d_RThighUpLeg_y"
  %".1523" = fmul double %"V_FB_R3_y", %"W_FB_R3_01"
  %".1524" = fadd double %"V_RHipSag_x", %"WD_r_hip_x"
  %".1525" = fmul double %"W_RHipSag_00", %".1524"
  %".1526" = fadd double %".1523", %".1525"
  %".1527" = fadd double %"V_RHipSag_z", %"WD_r_hip_z"
  %".1528" = fmul double %"W_RHipSag_02", %".1527"
  %"V_0_19" = fadd double %".1526", %".1528"
  %".1530" = fmul double %"V_FB_R3_y", %"W_FB_R3_11"
  %".1531" = fadd double %"V_RHipSag_x", %"WD_r_hip_x"
  %".1532" = fmul double %"W_RHipSag_10", %".1531"
  %".1533" = fadd double %".1530", %".1532"
  %".1534" = fadd double %"V_RHipSag_z", %"WD_r_hip_z"
  %".1535" = fmul double %"W_RHipSag_12", %".1534"
  %"V_1_19" = fadd double %".1533", %".1535"
  %".1537" = fmul double %"V_FB_R3_y", %"W_FB_R3_21"
  %".1538" = fadd double %"V_RHipSag_x", %"WD_r_hip_x"
  %".1539" = fmul double %"W_RHipSag_20", %".1538"
  %".1540" = fadd double %".1537", %".1539"
  %".1541" = fadd double %"V_RHipSag_z", %"WD_r_hip_z"
  %".1542" = fmul double %"W_RHipSag_22", %".1541"
  %"V_2_19" = fadd double %".1540", %".1542"
  %".1544" = fmul double %"OM_RHipSag_y", %"W_FB_R3_01"
  %".1545" = fmul double %"OMp_RHipSag_x", %"W_RHipSag_00"
  %".1546" = fadd double %".1544", %".1545"
  %".1547" = fmul double %"OMp_RHipSag_z", %"W_RHipSag_02"
  %"OM_0_19" = fadd double %".1546", %".1547"
  %".1549" = fmul double %"OM_RHipSag_y", %"W_FB_R3_11"
  %".1550" = fmul double %"OMp_RHipSag_x", %"W_RHipSag_10"
  %".1551" = fadd double %".1549", %".1550"
  %".1552" = fmul double %"OMp_RHipSag_z", %"W_RHipSag_12"
  %"OM_1_19" = fadd double %".1551", %".1552"
  %".1554" = fmul double %"OM_RHipSag_y", %"W_FB_R3_21"
  %".1555" = fmul double %"OMp_RHipSag_x", %"W_RHipSag_20"
  %".1556" = fadd double %".1554", %".1555"
  %".1557" = fmul double %"OMp_RHipSag_z", %"W_RHipSag_22"
  %"OM_2_19" = fadd double %".1556", %".1557"
  %".1559" = fmul double %"W_FB_R3_01", %"d_LThighUpLeg_y"
  %"PT_l_hip_x" = fadd double %"P_LHipSag_x", %".1559"
  %".1561" = fmul double %"W_FB_R3_11", %"d_LThighUpLeg_y"
  %"PT_l_hip_y" = fadd double %"P_LHipSag_y", %".1561"
  %".1563" = fmul double %"W_FB_R3_21", %"d_LThighUpLeg_y"
  %"PT_l_hip_z" = fadd double %"P_LHipSag_z", %".1563"
  %".1565" = fsub double 0x8000000000000000, %"OMp_LHipSag_z"
  %"WD_l_hip_x" = fmul double %".1565", %"d_LThighUpLeg_y"
  %"WD_l_hip_z" = fmul double %"OMp_LHipSag_x", %"d_LThighUpLeg_y"
  %".1568" = fmul double %"V_FB_R3_y", %"W_FB_R3_01"
  %".1569" = fadd double %"V_LHipSag_x", %"WD_l_hip_x"
  %".1570" = fmul double %"W_LHipSag_00", %".1569"
  %".1571" = fadd double %".1568", %".1570"
  %".1572" = fadd double %"V_LHipSag_z", %"WD_l_hip_z"
  %".1573" = fmul double %"W_LHipSag_02", %".1572"
  %"V_0_20" = fadd double %".1571", %".1573"
  %".1575" = fmul double %"V_FB_R3_y", %"W_FB_R3_11"
  %".1576" = fadd double %"V_LHipSag_x", %"WD_l_hip_x"
  %".1577" = fmul double %"W_LHipSag_10", %".1576"
  %".1578" = fadd double %".1575", %".1577"
  %".1579" = fadd double %"V_LHipSag_z", %"WD_l_hip_z"
  %".1580" = fmul double %"W_LHipSag_12", %".1579"
  %"V_1_20" = fadd double %".1578", %".1580"
  %".1582" = fmul double %"V_FB_R3_y", %"W_FB_R3_21"
  %".1583" = fadd double %"V_LHipSag_x", %"WD_l_hip_x"
  %".1584" = fmul double %"W_LHipSag_20", %".1583"
  %".1585" = fadd double %".1582", %".1584"
  %".1586" = fadd double %"V_LHipSag_z", %"WD_l_hip_z"
  %".1587" = fmul double %"W_LHipSag_22", %".1586"
  %"V_2_20" = fadd double %".1585", %".1587"
  %".1589" = fmul double %"OM_LHipSag_y", %"W_FB_R3_01"
  %".1590" = fmul double %"OMp_LHipSag_x", %"W_LHipSag_00"
  %".1591" = fadd double %".1589", %".1590"
  %".1592" = fmul double %"OMp_LHipSag_z", %"W_LHipSag_02"
  %"OM_0_20" = fadd double %".1591", %".1592"
  %".1594" = fmul double %"OM_LHipSag_y", %"W_FB_R3_11"
  %".1595" = fmul double %"OMp_LHipSag_x", %"W_LHipSag_10"
  %".1596" = fadd double %".1594", %".1595"
  %".1597" = fmul double %"OMp_LHipSag_z", %"W_LHipSag_12"
  %"OM_1_20" = fadd double %".1596", %".1597"
  %".1599" = fmul double %"OM_LHipSag_y", %"W_FB_R3_21"
  %".1600" = fmul double %"OMp_LHipSag_x", %"W_LHipSag_20"
  %".1601" = fadd double %".1599", %".1600"
  %".1602" = fmul double %"OMp_LHipSag_z", %"W_LHipSag_22"
  %"OM_2_20" = fadd double %".1601", %".1602"
  %".1604" = fmul double %"S_FB_R2", %"V_FB_R2_z"
  %".1605" = fmul double %"V_FB_R3_x", %"W_FB_R3_00"
  %".1606" = fadd double %".1604", %".1605"
  %".1607" = fmul double %"V_FB_R3_y", %"W_FB_R3_01"
  %"V_0_21" = fadd double %".1606", %".1607"
  %".1609" = fmul double %"V_FB_R2_z", %"W_FB_R2_12"
  %".1610" = fmul double %"V_FB_R3_x", %"W_FB_R3_10"
  %".1611" = fadd double %".1609", %".1610"
  %".1612" = fmul double %"V_FB_R3_y", %"W_FB_R3_11"
  %"V_1_21" = fadd double %".1611", %".1612"
  %".1614" = fmul double %"V_FB_R2_z", %"W_FB_R2_22"
  %".1615" = fmul double %"V_FB_R3_x", %"W_FB_R3_20"
  %".1616" = fadd double %".1614", %".1615"
  %".1617" = fmul double %"V_FB_R3_y", %"W_FB_R3_21"
  %"V_2_21" = fadd double %".1616", %".1617"
  %".1619" = fmul double %"OM_FB_R3_z", %"S_FB_R2"
  %".1620" = fmul double %"OMp_FB_R3_x", %"W_FB_R3_00"
  %".1621" = fadd double %".1619", %".1620"
  %".1622" = fmul double %"OMp_FB_R3_y", %"W_FB_R3_01"
  %"OM_0_21" = fadd double %".1621", %".1622"
  %".1624" = fmul double %"OM_FB_R3_z", %"W_FB_R2_12"
  %".1625" = fmul double %"OMp_FB_R3_x", %"W_FB_R3_10"
  %".1626" = fadd double %".1624", %".1625"
  %".1627" = fmul double %"OMp_FB_R3_y", %"W_FB_R3_11"
  %"OM_1_21" = fadd double %".1626", %".1627"
  %".1629" = fmul double %"OM_FB_R3_z", %"W_FB_R2_22"
  %".1630" = fmul double %"OMp_FB_R3_x", %"W_FB_R3_20"
  %".1631" = fadd double %".1629", %".1630"
  %".1632" = fmul double %"OMp_FB_R3_y", %"W_FB_R3_21"
  %"OM_2_21" = fadd double %".1631", %".1632"
  %".1634" = getelementptr inbounds double, double* %"params", i64 314
  %"d_imu_link_z" = load double, double* %".1634"
  %".1636" = fmul double %"S_FB_R2", %"d_imu_link_z"
  %".1637" = fadd double %"q_FB_T1", %".1636"
  %".1638" = getelementptr inbounds double, double* %"params", i64 312
  %"d_imu_link_x" = load double, double* %".1638"
  %".1640" = fmul double %"W_FB_R3_00", %"d_imu_link_x"
  %".1641" = fadd double %".1637", %".1640"
  %".1642" = getelementptr inbounds double, double* %"params", i64 313
  %"d_imu_link_y" = load double, double* %".1642"
  %".1644" = fmul double %"W_FB_R3_01", %"d_imu_link_y"
  %"PT_imu_x" = fadd double %".1641", %".1644"
  %".1646" = fmul double %"W_FB_R2_12", %"d_imu_link_z"
  %".1647" = fadd double %"q_FB_T2", %".1646"
  %".1648" = fmul double %"W_FB_R3_10", %"d_imu_link_x"
  %".1649" = fadd double %".1647", %".1648"
  %".1650" = fmul double %"W_FB_R3_11", %"d_imu_link_y"
  %"PT_imu_y" = fadd double %".1649", %".1650"
  %".1652" = fmul double %"W_FB_R2_22", %"d_imu_link_z"
  %".1653" = fadd double %"q_FB_T3", %".1652"
  %".1654" = fmul double %"W_FB_R3_20", %"d_imu_link_x"
  %".1655" = fadd double %".1653", %".1654"
  %".1656" = fmul double %"W_FB_R3_21", %"d_imu_link_y"
  %"PT_imu_z" = fadd double %".1655", %".1656"
  %".1658" = fmul double %"OMp_FB_R3_y", %"d_imu_link_z"
  %".1659" = fmul double %"OM_FB_R3_z", %"d_imu_link_y"
  %"WD_imu_x" = fsub double %".1658", %".1659"
  %".1661" = fmul double %"OM_FB_R3_z", %"d_imu_link_x"
  %".1662" = fmul double %"OMp_FB_R3_x", %"d_imu_link_z"
  %"WD_imu_y" = fsub double %".1661", %".1662"
  %".1664" = fmul double %"OMp_FB_R3_x", %"d_imu_link_y"
  %".1665" = fmul double %"OMp_FB_R3_y", %"d_imu_link_x"
  %"WD_imu_z" = fsub double %".1664", %".1665"
  %".1667" = fadd double %"V_FB_R2_z", %"WD_imu_z"
  %".1668" = fmul double %"S_FB_R2", %".1667"
  %".1669" = fadd double %"V_FB_R3_x", %"WD_imu_x"
  %".1670" = fmul double %"W_FB_R3_00", %".1669"
  %".1671" = fadd double %".1668", %".1670"
  %".1672" = fadd double %"V_FB_R3_y", %"WD_imu_y"
  %".1673" = fmul double %"W_FB_R3_01", %".1672"
  %"V_0_22" = fadd double %".1671", %".1673"
  %".1675" = fadd double %"V_FB_R2_z", %"WD_imu_z"
  %".1676" = fmul double %"W_FB_R2_12", %".1675"
  %".1677" = fadd double %"V_FB_R3_x", %"WD_imu_x"
  %".1678" = fmul double %"W_FB_R3_10", %".1677"
  %".1679" = fadd double %".1676", %".1678"
  %".1680" = fadd double %"V_FB_R3_y", %"WD_imu_y"
  %".1681" = fmul double %"W_FB_R3_11", %".1680"
  %"V_1_22" = fadd double %".1679", %".1681"
  %".1683" = fadd double %"V_FB_R2_z", %"WD_imu_z"
  %".1684" = fmul double %"W_FB_R2_22", %".1683"
  %".1685" = fadd double %"V_FB_R3_x", %"WD_imu_x"
  %".1686" = fmul double %"W_FB_R3_20", %".1685"
  %".1687" = fadd double %".1684", %".1686"
  %".1688" = fadd double %"V_FB_R3_y", %"WD_imu_y"
  %".1689" = fmul double %"W_FB_R3_21", %".1688"
  %"V_2_22" = fadd double %".1687", %".1689"
  %".1691" = fmul double %"OM_FB_R3_z", %"S_FB_R2"
  %".1692" = fmul double %"OMp_FB_R3_x", %"W_FB_R3_00"
  %".1693" = fadd double %".1691", %".1692"
  %".1694" = fmul double %"OMp_FB_R3_y", %"W_FB_R3_01"
  %"OM_0_22" = fadd double %".1693", %".1694"
  %".1696" = fmul double %"OM_FB_R3_z", %"W_FB_R2_12"
  %".1697" = fmul double %"OMp_FB_R3_x", %"W_FB_R3_10"
  %".1698" = fadd double %".1696", %".1697"
  %".1699" = fmul double %"OMp_FB_R3_y", %"W_FB_R3_11"
  %"OM_1_22" = fadd double %".1698", %".1699"
  %".1701" = fmul double %"OM_FB_R3_z", %"W_FB_R2_22"
  %".1702" = fmul double %"OMp_FB_R3_x", %"W_FB_R3_20"
  %".1703" = fadd double %".1701", %".1702"
  %".1704" = fmul double %"OMp_FB_R3_y", %"W_FB_R3_21"
  %"OM_2_22" = fadd double %".1703", %".1704"
  %".1706" = getelementptr inbounds double, double* %"params", i64 169
  %"d_DWL_x" = load double, double* %".1706"
  %".1708" = getelementptr inbounds double, double* %"params", i64 417
  %"dpt_trunk_com_x" = load double, double* %".1708"
  %"d_trunk_com_x" = fadd double %"d_DWL_x", %"dpt_trunk_com_x"
  %".1711" = getelementptr inbounds double, double* %"params", i64 171
  %"d_DWL_z" = load double, double* %".1711"
  %".1713" = getelementptr inbounds double, double* %"params", i64 197
  %"d_DWYTorso_z" = load double, double* %".1713"
  %".1715" = fadd double %"d_DWL_z", %"d_DWYTorso_z"
  %".1716" = getelementptr inbounds double, double* %"params", i64 419
  %"dpt_trunk_com_z" = load double, double* %".1716"
  %"d_trunk_com_z" = fadd double %".1715", %"dpt_trunk_com_z"
  %".1719" = fmul double %"S_FB_R2", %"d_trunk_com_z"
  %".1720" = fadd double %"q_FB_T1", %".1719"
  %".1721" = fmul double %"W_FB_R3_00", %"d_trunk_com_x"
  %".1722" = fadd double %".1720", %".1721"
  %".1723" = getelementptr inbounds double, double* %"params", i64 418
  %"dpt_trunk_com_y" = load double, double* %".1723"
  %".1725" = fmul double %"W_FB_R3_01", %"dpt_trunk_com_y"
  %"PT_trunk_com_x" = fadd double %".1722", %".1725"
  %".1727" = fmul double %"W_FB_R2_12", %"d_trunk_com_z"
  %".1728" = fadd double %"q_FB_T2", %".1727"
  %".1729" = fmul double %"W_FB_R3_10", %"d_trunk_com_x"
  %".1730" = fadd double %".1728", %".1729"
  %".1731" = fmul double %"W_FB_R3_11", %"dpt_trunk_com_y"
  %"PT_trunk_com_y" = fadd double %".1730", %".1731"
  %".1733" = fmul double %"W_FB_R2_22", %"d_trunk_com_z"
  %".1734" = fadd double %"q_FB_T3", %".1733"
  %".1735" = fmul double %"W_FB_R3_20", %"d_trunk_com_x"
  %".1736" = fadd double %".1734", %".1735"
  %".1737" = fmul double %"W_FB_R3_21", %"dpt_trunk_com_y"
  %"PT_trunk_com_z" = fadd double %".1736", %".1737"
  %".1739" = fmul double %"OMp_FB_R3_y", %"d_trunk_com_z"
  %".1740" = fmul double %"OM_FB_R3_z", %"dpt_trunk_com_y"
  %"WD_trunk_com_x" = fsub double %".1739", %".1740"
  %".1742" = fmul double %"OM_FB_R3_z", %"d_trunk_com_x"
  %".1743" = fmul double %"OMp_FB_R3_x", %"d_trunk_com_z"
  %"WD_trunk_com_y" = fsub double %".1742", %".1743"
  %".1745" = fmul double %"OMp_FB_R3_x", %"dpt_trunk_com_y"
  %".1746" = fmul double %"OMp_FB_R3_y", %"d_trunk_com_x"
  %"WD_trunk_com_z" = fsub double %".1745", %".1746"
  %".1748" = fadd double %"V_FB_R2_z", %"WD_trunk_com_z"
  %".1749" = fmul double %"S_FB_R2", %".1748"
  %".1750" = fadd double %"V_FB_R3_x", %"WD_trunk_com_x"
  %".1751" = fmul double %"W_FB_R3_00", %".1750"
  %".1752" = fadd double %".1749", %".1751"
  %".1753" = fadd double %"V_FB_R3_y", %"WD_trunk_com_y"
  %".1754" = fmul double %"W_FB_R3_01", %".1753"
  %"V_0_23" = fadd double %".1752", %".1754"
  %".1756" = fadd double %"V_FB_R2_z", %"WD_trunk_com_z"
  %".1757" = fmul double %"W_FB_R2_12", %".1756"
  %".1758" = fadd double %"V_FB_R3_x", %"WD_trunk_com_x"
  %".1759" = fmul double %"W_FB_R3_10", %".1758"
  %".1760" = fadd double %".1757", %".1759"
  %".1761" = fadd double %"V_FB_R3_y", %"WD_trunk_com_y"
  %".1762" = fmul double %"W_FB_R3_11", %".1761"
  %"V_1_23" = fadd double %".1760", %".1762"
  %".1764" = fadd double %"V_FB_R2_z", %"WD_trunk_com_z"
  %".1765" = fmul double %"W_FB_R2_22", %".1764"
  %".1766" = fadd double %"V_FB_R3_x", %"WD_trunk_com_x"
  %".1767" = fmul double %"W_FB_R3_20", %".1766"
  %".1768" = fadd double %".1765", %".1767"
  %".1769" = fadd double %"V_FB_R3_y", %"WD_trunk_com_y"
  %".1770" = fmul double %"W_FB_R3_21", %".1769"
  %"V_2_23" = fadd double %".1768", %".1770"
  %".1772" = fmul double %"OM_FB_R3_z", %"S_FB_R2"
  %".1773" = fmul double %"OMp_FB_R3_x", %"W_FB_R3_00"
  %".1774" = fadd double %".1772", %".1773"
  %".1775" = fmul double %"OMp_FB_R3_y", %"W_FB_R3_01"
  %"OM_0_23" = fadd double %".1774", %".1775"
  %".1777" = fmul double %"OM_FB_R3_z", %"W_FB_R2_12"
  %".1778" = fmul double %"OMp_FB_R3_x", %"W_FB_R3_10"
  %".1779" = fadd double %".1777", %".1778"
  %".1780" = fmul double %"OMp_FB_R3_y", %"W_FB_R3_11"
  %"OM_1_23" = fadd double %".1779", %".1780"
  %".1782" = fmul double %"OM_FB_R3_z", %"W_FB_R2_22"
  %".1783" = fmul double %"OMp_FB_R3_x", %"W_FB_R3_20"
  %".1784" = fadd double %".1782", %".1783"
  %".1785" = fmul double %"OMp_FB_R3_y", %"W_FB_R3_21"
  %"OM_2_23" = fadd double %".1784", %".1785"
  %".1787" = getelementptr inbounds double, double* %"params", i64 420
  %"dpt_r_neck_x" = load double, double* %".1787"
  %"d_r_neck_x" = fadd double %"d_DWL_x", %"dpt_r_neck_x"
  %".1790" = fadd double %"d_DWL_z", %"d_DWYTorso_z"
  %".1791" = getelementptr inbounds double, double* %"params", i64 422
  %"dpt_r_neck_z" = load double, double* %".1791"
  %"d_r_neck_z" = fadd double %".1790", %"dpt_r_neck_z"
  %".1794" = fmul double %"S_FB_R2", %"d_r_neck_z"
  %".1795" = fadd double %"q_FB_T1", %".1794"
  %".1796" = fmul double %"W_FB_R3_00", %"d_r_neck_x"
  %".1797" = fadd double %".1795", %".1796"
  %".1798" = getelementptr inbounds double, double* %"params", i64 421
  %"dpt_r_neck_y" = load double, double* %".1798"
  %".1800" = fmul double %"W_FB_R3_01", %"dpt_r_neck_y"
  %"PT_r_neck_x" = fadd double %".1797", %".1800"
  %".1802" = fmul double %"W_FB_R2_12", %"d_r_neck_z"
  %".1803" = fadd double %"q_FB_T2", %".1802"
  %".1804" = fmul double %"W_FB_R3_10", %"d_r_neck_x"
  %".1805" = fadd double %".1803", %".1804"
  %".1806" = fmul double %"W_FB_R3_11", %"dpt_r_neck_y"
  %"PT_r_neck_y" = fadd double %".1805", %".1806"
  %".1808" = fmul double %"W_FB_R2_22", %"d_r_neck_z"
  %".1809" = fadd double %"q_FB_T3", %".1808"
  %".1810" = fmul double %"W_FB_R3_20", %"d_r_neck_x"
  %".1811" = fadd double %".1809", %".1810"
  %".1812" = fmul double %"W_FB_R3_21", %"dpt_r_neck_y"
  %"PT_r_neck_z" = fadd double %".1811", %".1812"
  %".1814" = fmul double %"OMp_FB_R3_y", %"d_r_neck_z"
  %".1815" = fmul double %"OM_FB_R3_z", %"dpt_r_neck_y"
  %"WD_r_neck_x" = fsub double %".1814", %".1815"
  %".1817" = fmul double %"OM_FB_R3_z", %"d_r_neck_x"
  %".1818" = fmul double %"OMp_FB_R3_x", %"d_r_neck_z"
  %"WD_r_neck_y" = fsub double %".1817", %".1818"
  %".1820" = fmul double %"OMp_FB_R3_x", %"dpt_r_neck_y"
  %".1821" = fmul double %"OMp_FB_R3_y", %"d_r_neck_x"
  %"WD_r_neck_z" = fsub double %".1820", %".1821"
  %".1823" = fadd double %"V_FB_R2_z", %"WD_r_neck_z"
  %".1824" = fmul double %"S_FB_R2", %".1823"
  %".1825" = fadd double %"V_FB_R3_x", %"WD_r_neck_x"
  %".1826" = fmul double %"W_FB_R3_00", %".1825"
  %".1827" = fadd double %".1824", %".1826"
  %".1828" = fadd double %"V_FB_R3_y", %"WD_r_neck_y"
  %".1829" = fmul double %"W_FB_R3_01", %".1828"
  %"V_0_24" = fadd double %".1827", %".1829"
  %".1831" = fadd double %"V_FB_R2_z", %"WD_r_neck_z"
  %".1832" = fmul double %"W_FB_R2_12", %".1831"
  %".1833" = fadd double %"V_FB_R3_x", %"WD_r_neck_x"
  %".1834" = fmul double %"W_FB_R3_10", %".1833"
  %".1835" = fadd double %".1832", %".1834"
  %".1836" = fadd double %"V_FB_R3_y", %"WD_r_neck_y"
  %".1837" = fmul double %"W_FB_R3_11", %".1836"
  %"V_1_24" = fadd double %".1835", %".1837"
  %".1839" = fadd double %"V_FB_R2_z", %"WD_r_neck_z"
  %".1840" = fmul double %"W_FB_R2_22", %".1839"
  %".1841" = fadd double %"V_FB_R3_x", %"WD_r_neck_x"
  %".1842" = fmul double %"W_FB_R3_20", %".1841"
  %".1843" = fadd double %".1840", %".1842"
  %".1844" = fadd double %"V_FB_R3_y", %"WD_r_neck_y"
  %".1845" = fmul double %"W_FB_R3_21", %".1844"
  %"V_2_24" = fadd double %".1843", %".1845"
  %".1847" = fmul double %"OM_FB_R3_z", %"S_FB_R2"
  %".1848" = fmul double %"OMp_FB_R3_x", %"W_FB_R3_00"
  %".1849" = fadd double %".1847", %".1848"
  %".1850" = fmul double %"OMp_FB_R3_y", %"W_FB_R3_01"
  %"OM_0_24" = fadd double %".1849", %".1850"
  %".1852" = fmul double %"OM_FB_R3_z", %"W_FB_R2_12"
  %".1853" = fmul double %"OMp_FB_R3_x", %"W_FB_R3_10"
  %".1854" = fadd double %".1852", %".1853"
  %".1855" = fmul double %"OMp_FB_R3_y", %"W_FB_R3_11"
  %"OM_1_24" = fadd double %".1854", %".1855"
  %".1857" = fmul double %"OM_FB_R3_z", %"W_FB_R2_22"
  %".1858" = fmul double %"OMp_FB_R3_x", %"W_FB_R3_20"
  %".1859" = fadd double %".1857", %".1858"
  %".1860" = fmul double %"OMp_FB_R3_y", %"W_FB_R3_21"
  %"OM_2_24" = fadd double %".1859", %".1860"
  %".1862" = getelementptr inbounds double, double* %"params", i64 423
  %"dpt_l_neck_x" = load double, double* %".1862"
  %"d_l_neck_x" = fadd double %"d_DWL_x", %"dpt_l_neck_x"
  %".1865" = fadd double %"d_DWL_z", %"d_DWYTorso_z"
  %".1866" = getelementptr inbounds double, double* %"params", i64 425
  %"dpt_l_neck_z" = load double, double* %".1866"
  %"d_l_neck_z" = fadd double %".1865", %"dpt_l_neck_z"
  %".1869" = fmul double %"S_FB_R2", %"d_l_neck_z"
  %".1870" = fadd double %"q_FB_T1", %".1869"
  %".1871" = fmul double %"W_FB_R3_00", %"d_l_neck_x"
  %".1872" = fadd double %".1870", %".1871"
  %".1873" = getelementptr inbounds double, double* %"params", i64 424
  %"dpt_l_neck_y" = load double, double* %".1873"
  %".1875" = fmul double %"W_FB_R3_01", %"dpt_l_neck_y"
  %"PT_l_neck_x" = fadd double %".1872", %".1875"
  %".1877" = fmul double %"W_FB_R2_12", %"d_l_neck_z"
  %".1878" = fadd double %"q_FB_T2", %".1877"
  %".1879" = fmul double %"W_FB_R3_10", %"d_l_neck_x"
  %".1880" = fadd double %".1878", %".1879"
  %".1881" = fmul double %"W_FB_R3_11", %"dpt_l_neck_y"
  %"PT_l_neck_y" = fadd double %".1880", %".1881"
  %".1883" = fmul double %"W_FB_R2_22", %"d_l_neck_z"
  %".1884" = fadd double %"q_FB_T3", %".1883"
  %".1885" = fmul double %"W_FB_R3_20", %"d_l_neck_x"
  %".1886" = fadd double %".1884", %".1885"
  %".1887" = fmul double %"W_FB_R3_21", %"dpt_l_neck_y"
  %"PT_l_neck_z" = fadd double %".1886", %".1887"
  %".1889" = fmul double %"OMp_FB_R3_y", %"d_l_neck_z"
  %".1890" = fmul double %"OM_FB_R3_z", %"dpt_l_neck_y"
  %"WD_l_neck_x" = fsub double %".1889", %".1890"
  %".1892" = fmul double %"OM_FB_R3_z", %"d_l_neck_x"
  %".1893" = fmul double %"OMp_FB_R3_x", %"d_l_neck_z"
  %"WD_l_neck_y" = fsub double %".1892", %".1893"
  %".1895" = fmul double %"OMp_FB_R3_x", %"dpt_l_neck_y"
  %".1896" = fmul double %"OMp_FB_R3_y", %"d_l_neck_x"
  %"WD_l_neck_z" = fsub double %".1895", %".1896"
  %".1898" = fadd double %"V_FB_R2_z", %"WD_l_neck_z"
  %".1899" = fmul double %"S_FB_R2", %".1898"
  %".1900" = fadd double %"V_FB_R3_x", %"WD_l_neck_x"
  %".1901" = fmul double %"W_FB_R3_00", %".1900"
  %".1902" = fadd double %".1899", %".1901"
  %".1903" = fadd double %"V_FB_R3_y", %"WD_l_neck_y"
  %".1904" = fmul double %"W_FB_R3_01", %".1903"
  %"V_0_25" = fadd double %".1902", %".1904"
  %".1906" = fadd double %"V_FB_R2_z", %"WD_l_neck_z"
  %".1907" = fmul double %"W_FB_R2_12", %".1906"
  %".1908" = fadd double %"V_FB_R3_x", %"WD_l_neck_x"
  %".1909" = fmul double %"W_FB_R3_10", %".1908"
  %".1910" = fadd double %".1907", %".1909"
  %".1911" = fadd double %"V_FB_R3_y", %"WD_l_neck_y"
  %".1912" = fmul double %"W_FB_R3_11", %".1911"
  %"V_1_25" = fadd double %".1910", %".1912"
  %".1914" = fadd double %"V_FB_R2_z", %"WD_l_neck_z"
  %".1915" = fmul double %"W_FB_R2_22", %".1914"
  %".1916" = fadd double %"V_FB_R3_x", %"WD_l_neck_x"
  %".1917" = fmul double %"W_FB_R3_20", %".1916"
  %".1918" = fadd double %".1915", %".1917"
  %".1919" = fadd double %"V_FB_R3_y", %"WD_l_neck_y"
  %".1920" = fmul double %"W_FB_R3_21", %".1919"
  %"V_2_25" = fadd double %".1918", %".1920"
  %".1922" = fmul double %"OM_FB_R3_z", %"S_FB_R2"
  %".1923" = fmul double %"OMp_FB_R3_x", %"W_FB_R3_00"
  %".1924" = fadd double %".1922", %".1923"
  %".1925" = fmul double %"OMp_FB_R3_y", %"W_FB_R3_01"
  %"OM_0_25" = fadd double %".1924", %".1925"
  %".1927" = fmul double %"OM_FB_R3_z", %"W_FB_R2_12"
  %".1928" = fmul double %"OMp_FB_R3_x", %"W_FB_R3_10"
  %".1929" = fadd double %".1927", %".1928"
  %".1930" = fmul double %"OMp_FB_R3_y", %"W_FB_R3_11"
  %"OM_1_25" = fadd double %".1929", %".1930"
  %".1932" = fmul double %"OM_FB_R3_z", %"W_FB_R2_22"
  %".1933" = fmul double %"OMp_FB_R3_x", %"W_FB_R3_20"
  %".1934" = fadd double %".1932", %".1933"
  %".1935" = fmul double %"OMp_FB_R3_y", %"W_FB_R3_21"
  %"OM_2_25" = fadd double %".1934", %".1935"
  %".1937" = getelementptr inbounds double, double* %"params", i64 426
  %"dpt_r_rope_fixed_x" = load double, double* %".1937"
  %".1939" = getelementptr inbounds double, double* %"params", i64 427
  %"dpt_r_rope_fixed_y" = load double, double* %".1939"
  %".1941" = getelementptr inbounds double, double* %"params", i64 428
  %"dpt_r_rope_fixed_z" = load double, double* %".1941"
  %".1943" = getelementptr inbounds double, double* %"params", i64 429
  %"dpt_l_rope_fixed_x" = load double, double* %".1943"
  %".1945" = getelementptr inbounds double, double* %"params", i64 430
  %"dpt_l_rope_fixed_y" = load double, double* %".1945"
  %".1947" = getelementptr inbounds double, double* %"params", i64 431
  %"dpt_l_rope_fixed_z" = load double, double* %".1947"
  %".1949" = getelementptr inbounds double, double* %"P", i64 0
  store double %"PT_r_heel_x", double* %".1949"
  %".1951" = getelementptr inbounds double, double* %"P", i64 1
  store double %"PT_r_heel_y", double* %".1951"
  %".1953" = getelementptr inbounds double, double* %"P", i64 2
  store double %"PT_r_heel_z", double* %".1953"
  %".1955" = getelementptr inbounds double, double* %"V", i64 0
  store double %"V_0", double* %".1955"
  %".1957" = getelementptr inbounds double, double* %"V", i64 1
  store double %"V_1", double* %".1957"
  %".1959" = getelementptr inbounds double, double* %"V", i64 2
  store double %"V_2", double* %".1959"
  %".1961" = getelementptr inbounds double, double* %"OM", i64 0
  store double %"OM_0", double* %".1961"
  %".1963" = getelementptr inbounds double, double* %"OM", i64 1
  store double %"OM_1", double* %".1963"
  %".1965" = getelementptr inbounds double, double* %"OM", i64 2
  store double %"OM_2", double* %".1965"
  %".1967" = getelementptr inbounds double, double* %"R", i64 0
  store double %"W_RAnkSag_00", double* %".1967"
  %".1969" = getelementptr inbounds double, double* %"R", i64 1
  store double %"W_FB_R3_01", double* %".1969"
  %".1971" = getelementptr inbounds double, double* %"R", i64 2
  store double %"W_RAnkSag_02", double* %".1971"
  %".1973" = getelementptr inbounds double, double* %"R", i64 3
  store double %"W_RAnkSag_10", double* %".1973"
  %".1975" = getelementptr inbounds double, double* %"R", i64 4
  store double %"W_FB_R3_11", double* %".1975"
  %".1977" = getelementptr inbounds double, double* %"R", i64 5
  store double %"W_RAnkSag_12", double* %".1977"
  %".1979" = getelementptr inbounds double, double* %"R", i64 6
  store double %"W_RAnkSag_20", double* %".1979"
  %".1981" = getelementptr inbounds double, double* %"R", i64 7
  store double %"W_FB_R3_21", double* %".1981"
  %".1983" = getelementptr inbounds double, double* %"R", i64 8
  store double %"W_RAnkSag_22", double* %".1983"
  %".1985" = getelementptr inbounds double, double* %"P", i64 3
  store double %"PT_r_ball_x", double* %".1985"
  %".1987" = getelementptr inbounds double, double* %"P", i64 4
  store double %"PT_r_ball_y", double* %".1987"
  %".1989" = getelementptr inbounds double, double* %"P", i64 5
  store double %"PT_r_ball_z", double* %".1989"
  %".1991" = getelementptr inbounds double, double* %"V", i64 3
  store double %"V_0_2", double* %".1991"
  %".1993" = getelementptr inbounds double, double* %"V", i64 4
  store double %"V_1_2", double* %".1993"
  %".1995" = getelementptr inbounds double, double* %"V", i64 5
  store double %"V_2_2", double* %".1995"
  %".1997" = getelementptr inbounds double, double* %"OM", i64 3
  store double %"OM_0_2", double* %".1997"
  %".1999" = getelementptr inbounds double, double* %"OM", i64 4
  store double %"OM_1_2", double* %".1999"
  %".2001" = getelementptr inbounds double, double* %"OM", i64 5
  store double %"OM_2_2", double* %".2001"
  %".2003" = getelementptr inbounds double, double* %"R", i64 9
  store double %"W_RAnkSag_00", double* %".2003"
  %".2005" = getelementptr inbounds double, double* %"R", i64 10
  store double %"W_FB_R3_01", double* %".2005"
  %".2007" = getelementptr inbounds double, double* %"R", i64 11
  store double %"W_RAnkSag_02", double* %".2007"
  %".2009" = getelementptr inbounds double, double* %"R", i64 12
  store double %"W_RAnkSag_10", double* %".2009"
  %".2011" = getelementptr inbounds double, double* %"R", i64 13
  store double %"W_FB_R3_11", double* %".2011"
  %".2013" = getelementptr inbounds double, double* %"R", i64 14
  store double %"W_RAnkSag_12", double* %".2013"
  %".2015" = getelementptr inbounds double, double* %"R", i64 15
  store double %"W_RAnkSag_20", double* %".2015"
  %".2017" = getelementptr inbounds double, double* %"R", i64 16
  store double %"W_FB_R3_21", double* %".2017"
  %".2019" = getelementptr inbounds double, double* %"R", i64 17
  store double %"W_RAnkSag_22", double* %".2019"
  %".2021" = getelementptr inbounds double, double* %"P", i64 6
  store double %"PT_r_sole_front_left_x", double* %".2021"
  %".2023" = getelementptr inbounds double, double* %"P", i64 7
  store double %"PT_r_sole_front_left_y", double* %".2023"
  %".2025" = getelementptr inbounds double, double* %"P", i64 8
  store double %"PT_r_sole_front_left_z", double* %".2025"
  %".2027" = getelementptr inbounds double, double* %"V", i64 6
  store double %"V_0_3", double* %".2027"
  %".2029" = getelementptr inbounds double, double* %"V", i64 7
  store double %"V_1_3", double* %".2029"
  %".2031" = getelementptr inbounds double, double* %"V", i64 8
  store double %"V_2_3", double* %".2031"
  %".2033" = getelementptr inbounds double, double* %"OM", i64 6
  store double %"OM_0_3", double* %".2033"
  %".2035" = getelementptr inbounds double, double* %"OM", i64 7
  store double %"OM_1_3", double* %".2035"
  %".2037" = getelementptr inbounds double, double* %"OM", i64 8
  store double %"OM_2_3", double* %".2037"
  %".2039" = getelementptr inbounds double, double* %"R", i64 18
  store double %"W_RAnkSag_00", double* %".2039"
  %".2041" = getelementptr inbounds double, double* %"R", i64 19
  store double %"W_FB_R3_01", double* %".2041"
  %".2043" = getelementptr inbounds double, double* %"R", i64 20
  store double %"W_RAnkSag_02", double* %".2043"
  %".2045" = getelementptr inbounds double, double* %"R", i64 21
  store double %"W_RAnkSag_10", double* %".2045"
  %".2047" = getelementptr inbounds double, double* %"R", i64 22
  store double %"W_FB_R3_11", double* %".2047"
  %".2049" = getelementptr inbounds double, double* %"R", i64 23
  store double %"W_RAnkSag_12", double* %".2049"
  %".2051" = getelementptr inbounds double, double* %"R", i64 24
  store double %"W_RAnkSag_20", double* %".2051"
  %".2053" = getelementptr inbounds double, double* %"R", i64 25
  store double %"W_FB_R3_21", double* %".2053"
  %".2055" = getelementptr inbounds double, double* %"R", i64 26
  store double %"W_RAnkSag_22", double* %".2055"
  %".2057" = getelementptr inbounds double, double* %"P", i64 9
  store double %"PT_r_sole_front_right_x", double* %".2057"
  %".2059" = getelementptr inbounds double, double* %"P", i64 10
  store double %"PT_r_sole_front_right_y", double* %".2059"
  %".2061" = getelementptr inbounds double, double* %"P", i64 11
  store double %"PT_r_sole_front_right_z", double* %".2061"
  %".2063" = getelementptr inbounds double, double* %"V", i64 9
  store double %"V_0_4", double* %".2063"
  %".2065" = getelementptr inbounds double, double* %"V", i64 10
  store double %"V_1_4", double* %".2065"
  %".2067" = getelementptr inbounds double, double* %"V", i64 11
  store double %"V_2_4", double* %".2067"
  %".2069" = getelementptr inbounds double, double* %"OM", i64 9
  store double %"OM_0_4", double* %".2069"
  %".2071" = getelementptr inbounds double, double* %"OM", i64 10
  store double %"OM_1_4", double* %".2071"
  %".2073" = getelementptr inbounds double, double* %"OM", i64 11
  store double %"OM_2_4", double* %".2073"
  %".2075" = getelementptr inbounds double, double* %"R", i64 27
  store double %"W_RAnkSag_00", double* %".2075"
  %".2077" = getelementptr inbounds double, double* %"R", i64 28
  store double %"W_FB_R3_01", double* %".2077"
  %".2079" = getelementptr inbounds double, double* %"R", i64 29
  store double %"W_RAnkSag_02", double* %".2079"
  %".2081" = getelementptr inbounds double, double* %"R", i64 30
  store double %"W_RAnkSag_10", double* %".2081"
  %".2083" = getelementptr inbounds double, double* %"R", i64 31
  store double %"W_FB_R3_11", double* %".2083"
  %".2085" = getelementptr inbounds double, double* %"R", i64 32
  store double %"W_RAnkSag_12", double* %".2085"
  %".2087" = getelementptr inbounds double, double* %"R", i64 33
  store double %"W_RAnkSag_20", double* %".2087"
  %".2089" = getelementptr inbounds double, double* %"R", i64 34
  store double %"W_FB_R3_21", double* %".2089"
  %".2091" = getelementptr inbounds double, double* %"R", i64 35
  store double %"W_RAnkSag_22", double* %".2091"
  %".2093" = getelementptr inbounds double, double* %"P", i64 12
  store double %"PT_r_sole_back_left_x", double* %".2093"
  %".2095" = getelementptr inbounds double, double* %"P", i64 13
  store double %"PT_r_sole_back_left_y", double* %".2095"
  %".2097" = getelementptr inbounds double, double* %"P", i64 14
  store double %"PT_r_sole_back_left_z", double* %".2097"
  %".2099" = getelementptr inbounds double, double* %"V", i64 12
  store double %"V_0_5", double* %".2099"
  %".2101" = getelementptr inbounds double, double* %"V", i64 13
  store double %"V_1_5", double* %".2101"
  %".2103" = getelementptr inbounds double, double* %"V", i64 14
  store double %"V_2_5", double* %".2103"
  %".2105" = getelementptr inbounds double, double* %"OM", i64 12
  store double %"OM_0_5", double* %".2105"
  %".2107" = getelementptr inbounds double, double* %"OM", i64 13
  store double %"OM_1_5", double* %".2107"
  %".2109" = getelementptr inbounds double, double* %"OM", i64 14
  store double %"OM_2_5", double* %".2109"
  %".2111" = getelementptr inbounds double, double* %"R", i64 36
  store double %"W_RAnkSag_00", double* %".2111"
  %".2113" = getelementptr inbounds double, double* %"R", i64 37
  store double %"W_FB_R3_01", double* %".2113"
  %".2115" = getelementptr inbounds double, double* %"R", i64 38
  store double %"W_RAnkSag_02", double* %".2115"
  %".2117" = getelementptr inbounds double, double* %"R", i64 39
  store double %"W_RAnkSag_10", double* %".2117"
  %".2119" = getelementptr inbounds double, double* %"R", i64 40
  store double %"W_FB_R3_11", double* %".2119"
  %".2121" = getelementptr inbounds double, double* %"R", i64 41
  store double %"W_RAnkSag_12", double* %".2121"
  %".2123" = getelementptr inbounds double, double* %"R", i64 42
  store double %"W_RAnkSag_20", double* %".2123"
  %".2125" = getelementptr inbounds double, double* %"R", i64 43
  store double %"W_FB_R3_21", double* %".2125"
  %".2127" = getelementptr inbounds double, double* %"R", i64 44
  store double %"W_RAnkSag_22", double* %".2127"
  %".2129" = getelementptr inbounds double, double* %"P", i64 15
  store double %"PT_r_sole_back_right_x", double* %".2129"
  %".2131" = getelementptr inbounds double, double* %"P", i64 16
  store double %"PT_r_sole_back_right_y", double* %".2131"
  %".2133" = getelementptr inbounds double, double* %"P", i64 17
  store double %"PT_r_sole_back_right_z", double* %".2133"
  %".2135" = getelementptr inbounds double, double* %"V", i64 15
  store double %"V_0_6", double* %".2135"
  %".2137" = getelementptr inbounds double, double* %"V", i64 16
  store double %"V_1_6", double* %".2137"
  %".2139" = getelementptr inbounds double, double* %"V", i64 17
  store double %"V_2_6", double* %".2139"
  %".2141" = getelementptr inbounds double, double* %"OM", i64 15
  store double %"OM_0_6", double* %".2141"
  %".2143" = getelementptr inbounds double, double* %"OM", i64 16
  store double %"OM_1_6", double* %".2143"
  %".2145" = getelementptr inbounds double, double* %"OM", i64 17
  store double %"OM_2_6", double* %".2145"
  %".2147" = getelementptr inbounds double, double* %"R", i64 45
  store double %"W_RAnkSag_00", double* %".2147"
  %".2149" = getelementptr inbounds double, double* %"R", i64 46
  store double %"W_FB_R3_01", double* %".2149"
  %".2151" = getelementptr inbounds double, double* %"R", i64 47
  store double %"W_RAnkSag_02", double* %".2151"
  %".2153" = getelementptr inbounds double, double* %"R", i64 48
  store double %"W_RAnkSag_10", double* %".2153"
  %".2155" = getelementptr inbounds double, double* %"R", i64 49
  store double %"W_FB_R3_11", double* %".2155"
  %".2157" = getelementptr inbounds double, double* %"R", i64 50
  store double %"W_RAnkSag_12", double* %".2157"
  %".2159" = getelementptr inbounds double, double* %"R", i64 51
  store double %"W_RAnkSag_20", double* %".2159"
  %".2161" = getelementptr inbounds double, double* %"R", i64 52
  store double %"W_FB_R3_21", double* %".2161"
  %".2163" = getelementptr inbounds double, double* %"R", i64 53
  store double %"W_RAnkSag_22", double* %".2163"
  %".2165" = getelementptr inbounds double, double* %"P", i64 18
  store double %"PT_r_sole_x", double* %".2165"
  %".2167" = getelementptr inbounds double, double* %"P", i64 19
  store double %"PT_r_sole_y", double* %".2167"
  %".2169" = getelementptr inbounds double, double* %"P", i64 20
  store double %"PT_r_sole_z", double* %".2169"
  %".2171" = getelementptr inbounds double, double* %"V", i64 18
  store double %"V_0_7", double* %".2171"
  %".2173" = getelementptr inbounds double, double* %"V", i64 19
  store double %"V_1_7", double* %".2173"
  %".2175" = getelementptr inbounds double, double* %"V", i64 20
  store double %"V_2_7", double* %".2175"
  %".2177" = getelementptr inbounds double, double* %"OM", i64 18
  store double %"OM_0_7", double* %".2177"
  %".2179" = getelementptr inbounds double, double* %"OM", i64 19
  store double %"OM_1_7", double* %".2179"
  %".2181" = getelementptr inbounds double, double* %"OM", i64 20
  store double %"OM_2_7", double* %".2181"
  %".2183" = getelementptr inbounds double, double* %"R", i64 54
  store double %"W_RAnkSag_00", double* %".2183"
  %".2185" = getelementptr inbounds double, double* %"R", i64 55
  store double %"W_FB_R3_01", double* %".2185"
  %".2187" = getelementptr inbounds double, double* %"R", i64 56
  store double %"W_RAnkSag_02", double* %".2187"
  %".2189" = getelementptr inbounds double, double* %"R", i64 57
  store double %"W_RAnkSag_10", double* %".2189"
  %".2191" = getelementptr inbounds double, double* %"R", i64 58
  store double %"W_FB_R3_11", double* %".2191"
  %".2193" = getelementptr inbounds double, double* %"R", i64 59
  store double %"W_RAnkSag_12", double* %".2193"
  %".2195" = getelementptr inbounds double, double* %"R", i64 60
  store double %"W_RAnkSag_20", double* %".2195"
  %".2197" = getelementptr inbounds double, double* %"R", i64 61
  store double %"W_FB_R3_21", double* %".2197"
  %".2199" = getelementptr inbounds double, double* %"R", i64 62
  store double %"W_RAnkSag_22", double* %".2199"
  %".2201" = getelementptr inbounds double, double* %"P", i64 21
  store double %"PT_r_leg_ft_x", double* %".2201"
  %".2203" = getelementptr inbounds double, double* %"P", i64 22
  store double %"PT_r_leg_ft_y", double* %".2203"
  %".2205" = getelementptr inbounds double, double* %"P", i64 23
  store double %"PT_r_leg_ft_z", double* %".2205"
  %".2207" = getelementptr inbounds double, double* %"V", i64 21
  store double %"V_0_8", double* %".2207"
  %".2209" = getelementptr inbounds double, double* %"V", i64 22
  store double %"V_1_8", double* %".2209"
  %".2211" = getelementptr inbounds double, double* %"V", i64 23
  store double %"V_2_8", double* %".2211"
  %".2213" = getelementptr inbounds double, double* %"OM", i64 21
  store double %"OM_0_8", double* %".2213"
  %".2215" = getelementptr inbounds double, double* %"OM", i64 22
  store double %"OM_1_8", double* %".2215"
  %".2217" = getelementptr inbounds double, double* %"OM", i64 23
  store double %"OM_2_8", double* %".2217"
  %".2219" = getelementptr inbounds double, double* %"R", i64 63
  store double %"W_RAnkSag_00", double* %".2219"
  %".2221" = getelementptr inbounds double, double* %"R", i64 64
  store double %"W_FB_R3_01", double* %".2221"
  %".2223" = getelementptr inbounds double, double* %"R", i64 65
  store double %"W_RAnkSag_02", double* %".2223"
  %".2225" = getelementptr inbounds double, double* %"R", i64 66
  store double %"W_RAnkSag_10", double* %".2225"
  %".2227" = getelementptr inbounds double, double* %"R", i64 67
  store double %"W_FB_R3_11", double* %".2227"
  %".2229" = getelementptr inbounds double, double* %"R", i64 68
  store double %"W_RAnkSag_12", double* %".2229"
  %".2231" = getelementptr inbounds double, double* %"R", i64 69
  store double %"W_RAnkSag_20", double* %".2231"
  %".2233" = getelementptr inbounds double, double* %"R", i64 70
  store double %"W_FB_R3_21", double* %".2233"
  %".2235" = getelementptr inbounds double, double* %"R", i64 71
  store double %"W_RAnkSag_22", double* %".2235"
  %".2237" = getelementptr inbounds double, double* %"P", i64 24
  store double %"P_RAnkSag_x", double* %".2237"
  %".2239" = getelementptr inbounds double, double* %"P", i64 25
  store double %"P_RAnkSag_y", double* %".2239"
  %".2241" = getelementptr inbounds double, double* %"P", i64 26
  store double %"P_RAnkSag_z", double* %".2241"
  %".2243" = getelementptr inbounds double, double* %"V", i64 24
  store double %"V_0_9", double* %".2243"
  %".2245" = getelementptr inbounds double, double* %"V", i64 25
  store double %"V_1_9", double* %".2245"
  %".2247" = getelementptr inbounds double, double* %"V", i64 26
  store double %"V_2_9", double* %".2247"
  %".2249" = getelementptr inbounds double, double* %"OM", i64 24
  store double %"OM_0_9", double* %".2249"
  %".2251" = getelementptr inbounds double, double* %"OM", i64 25
  store double %"OM_1_9", double* %".2251"
  %".2253" = getelementptr inbounds double, double* %"OM", i64 26
  store double %"OM_2_9", double* %".2253"
  %".2255" = getelementptr inbounds double, double* %"R", i64 72
  store double %"W_RAnkSag_00", double* %".2255"
  %".2257" = getelementptr inbounds double, double* %"R", i64 73
  store double %"W_FB_R3_01", double* %".2257"
  %".2259" = getelementptr inbounds double, double* %"R", i64 74
  store double %"W_RAnkSag_02", double* %".2259"
  %".2261" = getelementptr inbounds double, double* %"R", i64 75
  store double %"W_RAnkSag_10", double* %".2261"
  %".2263" = getelementptr inbounds double, double* %"R", i64 76
  store double %"W_FB_R3_11", double* %".2263"
  %".2265" = getelementptr inbounds double, double* %"R", i64 77
  store double %"W_RAnkSag_12", double* %".2265"
  %".2267" = getelementptr inbounds double, double* %"R", i64 78
  store double %"W_RAnkSag_20", double* %".2267"
  %".2269" = getelementptr inbounds double, double* %"R", i64 79
  store double %"W_FB_R3_21", double* %".2269"
  %".2271" = getelementptr inbounds double, double* %"R", i64 80
  store double %"W_RAnkSag_22", double* %".2271"
  %".2273" = getelementptr inbounds double, double* %"P", i64 27
  store double %"PT_l_heel_x", double* %".2273"
  %".2275" = getelementptr inbounds double, double* %"P", i64 28
  store double %"PT_l_heel_y", double* %".2275"
  %".2277" = getelementptr inbounds double, double* %"P", i64 29
  store double %"PT_l_heel_z", double* %".2277"
  %".2279" = getelementptr inbounds double, double* %"V", i64 27
  store double %"V_0_10", double* %".2279"
  %".2281" = getelementptr inbounds double, double* %"V", i64 28
  store double %"V_1_10", double* %".2281"
  %".2283" = getelementptr inbounds double, double* %"V", i64 29
  store double %"V_2_10", double* %".2283"
  %".2285" = getelementptr inbounds double, double* %"OM", i64 27
  store double %"OM_0_10", double* %".2285"
  %".2287" = getelementptr inbounds double, double* %"OM", i64 28
  store double %"OM_1_10", double* %".2287"
  %".2289" = getelementptr inbounds double, double* %"OM", i64 29
  store double %"OM_2_10", double* %".2289"
  %".2291" = getelementptr inbounds double, double* %"R", i64 81
  store double %"W_LAnkSag_00", double* %".2291"
  %".2293" = getelementptr inbounds double, double* %"R", i64 82
  store double %"W_FB_R3_01", double* %".2293"
  %".2295" = getelementptr inbounds double, double* %"R", i64 83
  store double %"W_LAnkSag_02", double* %".2295"
  %".2297" = getelementptr inbounds double, double* %"R", i64 84
  store double %"W_LAnkSag_10", double* %".2297"
  %".2299" = getelementptr inbounds double, double* %"R", i64 85
  store double %"W_FB_R3_11", double* %".2299"
  %".2301" = getelementptr inbounds double, double* %"R", i64 86
  store double %"W_LAnkSag_12", double* %".2301"
  %".2303" = getelementptr inbounds double, double* %"R", i64 87
  store double %"W_LAnkSag_20", double* %".2303"
  %".2305" = getelementptr inbounds double, double* %"R", i64 88
  store double %"W_FB_R3_21", double* %".2305"
  %".2307" = getelementptr inbounds double, double* %"R", i64 89
  store double %"W_LAnkSag_22", double* %".2307"
  %".2309" = getelementptr inbounds double, double* %"P", i64 30
  store double %"PT_l_ball_x", double* %".2309"
  %".2311" = getelementptr inbounds double, double* %"P", i64 31
  store double %"PT_l_ball_y", double* %".2311"
  %".2313" = getelementptr inbounds double, double* %"P", i64 32
  store double %"PT_l_ball_z", double* %".2313"
  %".2315" = getelementptr inbounds double, double* %"V", i64 30
  store double %"V_0_11", double* %".2315"
  %".2317" = getelementptr inbounds double, double* %"V", i64 31
  store double %"V_1_11", double* %".2317"
  %".2319" = getelementptr inbounds double, double* %"V", i64 32
  store double %"V_2_11", double* %".2319"
  %".2321" = getelementptr inbounds double, double* %"OM", i64 30
  store double %"OM_0_11", double* %".2321"
  %".2323" = getelementptr inbounds double, double* %"OM", i64 31
  store double %"OM_1_11", double* %".2323"
  %".2325" = getelementptr inbounds double, double* %"OM", i64 32
  store double %"OM_2_11", double* %".2325"
  %".2327" = getelementptr inbounds double, double* %"R", i64 90
  store double %"W_LAnkSag_00", double* %".2327"
  %".2329" = getelementptr inbounds double, double* %"R", i64 91
  store double %"W_FB_R3_01", double* %".2329"
  %".2331" = getelementptr inbounds double, double* %"R", i64 92
  store double %"W_LAnkSag_02", double* %".2331"
  %".2333" = getelementptr inbounds double, double* %"R", i64 93
  store double %"W_LAnkSag_10", double* %".2333"
  %".2335" = getelementptr inbounds double, double* %"R", i64 94
  store double %"W_FB_R3_11", double* %".2335"
  %".2337" = getelementptr inbounds double, double* %"R", i64 95
  store double %"W_LAnkSag_12", double* %".2337"
  %".2339" = getelementptr inbounds double, double* %"R", i64 96
  store double %"W_LAnkSag_20", double* %".2339"
  %".2341" = getelementptr inbounds double, double* %"R", i64 97
  store double %"W_FB_R3_21", double* %".2341"
  %".2343" = getelementptr inbounds double, double* %"R", i64 98
  store double %"W_LAnkSag_22", double* %".2343"
  %".2345" = getelementptr inbounds double, double* %"P", i64 33
  store double %"PT_l_sole_front_left_x", double* %".2345"
  %".2347" = getelementptr inbounds double, double* %"P", i64 34
  store double %"PT_l_sole_front_left_y", double* %".2347"
  %".2349" = getelementptr inbounds double, double* %"P", i64 35
  store double %"PT_l_sole_front_left_z", double* %".2349"
  %".2351" = getelementptr inbounds double, double* %"V", i64 33
  store double %"V_0_12", double* %".2351"
  %".2353" = getelementptr inbounds double, double* %"V", i64 34
  store double %"V_1_12", double* %".2353"
  %".2355" = getelementptr inbounds double, double* %"V", i64 35
  store double %"V_2_12", double* %".2355"
  %".2357" = getelementptr inbounds double, double* %"OM", i64 33
  store double %"OM_0_12", double* %".2357"
  %".2359" = getelementptr inbounds double, double* %"OM", i64 34
  store double %"OM_1_12", double* %".2359"
  %".2361" = getelementptr inbounds double, double* %"OM", i64 35
  store double %"OM_2_12", double* %".2361"
  %".2363" = getelementptr inbounds double, double* %"R", i64 99
  store double %"W_LAnkSag_00", double* %".2363"
  %".2365" = getelementptr inbounds double, double* %"R", i64 100
  store double %"W_FB_R3_01", double* %".2365"
  %".2367" = getelementptr inbounds double, double* %"R", i64 101
  store double %"W_LAnkSag_02", double* %".2367"
  %".2369" = getelementptr inbounds double, double* %"R", i64 102
  store double %"W_LAnkSag_10", double* %".2369"
  %".2371" = getelementptr inbounds double, double* %"R", i64 103
  store double %"W_FB_R3_11", double* %".2371"
  %".2373" = getelementptr inbounds double, double* %"R", i64 104
  store double %"W_LAnkSag_12", double* %".2373"
  %".2375" = getelementptr inbounds double, double* %"R", i64 105
  store double %"W_LAnkSag_20", double* %".2375"
  %".2377" = getelementptr inbounds double, double* %"R", i64 106
  store double %"W_FB_R3_21", double* %".2377"
  %".2379" = getelementptr inbounds double, double* %"R", i64 107
  store double %"W_LAnkSag_22", double* %".2379"
  %".2381" = getelementptr inbounds double, double* %"P", i64 36
  store double %"PT_l_sole_front_right_x", double* %".2381"
  %".2383" = getelementptr inbounds double, double* %"P", i64 37
  store double %"PT_l_sole_front_right_y", double* %".2383"
  %".2385" = getelementptr inbounds double, double* %"P", i64 38
  store double %"PT_l_sole_front_right_z", double* %".2385"
  %".2387" = getelementptr inbounds double, double* %"V", i64 36
  store double %"V_0_13", double* %".2387"
  %".2389" = getelementptr inbounds double, double* %"V", i64 37
  store double %"V_1_13", double* %".2389"
  %".2391" = getelementptr inbounds double, double* %"V", i64 38
  store double %"V_2_13", double* %".2391"
  %".2393" = getelementptr inbounds double, double* %"OM", i64 36
  store double %"OM_0_13", double* %".2393"
  %".2395" = getelementptr inbounds double, double* %"OM", i64 37
  store double %"OM_1_13", double* %".2395"
  %".2397" = getelementptr inbounds double, double* %"OM", i64 38
  store double %"OM_2_13", double* %".2397"
  %".2399" = getelementptr inbounds double, double* %"R", i64 108
  store double %"W_LAnkSag_00", double* %".2399"
  %".2401" = getelementptr inbounds double, double* %"R", i64 109
  store double %"W_FB_R3_01", double* %".2401"
  %".2403" = getelementptr inbounds double, double* %"R", i64 110
  store double %"W_LAnkSag_02", double* %".2403"
  %".2405" = getelementptr inbounds double, double* %"R", i64 111
  store double %"W_LAnkSag_10", double* %".2405"
  %".2407" = getelementptr inbounds double, double* %"R", i64 112
  store double %"W_FB_R3_11", double* %".2407"
  %".2409" = getelementptr inbounds double, double* %"R", i64 113
  store double %"W_LAnkSag_12", double* %".2409"
  %".2411" = getelementptr inbounds double, double* %"R", i64 114
  store double %"W_LAnkSag_20", double* %".2411"
  %".2413" = getelementptr inbounds double, double* %"R", i64 115
  store double %"W_FB_R3_21", double* %".2413"
  %".2415" = getelementptr inbounds double, double* %"R", i64 116
  store double %"W_LAnkSag_22", double* %".2415"
  %".2417" = getelementptr inbounds double, double* %"P", i64 39
  store double %"PT_l_sole_back_left_x", double* %".2417"
  %".2419" = getelementptr inbounds double, double* %"P", i64 40
  store double %"PT_l_sole_back_left_y", double* %".2419"
  %".2421" = getelementptr inbounds double, double* %"P", i64 41
  store double %"PT_l_sole_back_left_z", double* %".2421"
  %".2423" = getelementptr inbounds double, double* %"V", i64 39
  store double %"V_0_14", double* %".2423"
  %".2425" = getelementptr inbounds double, double* %"V", i64 40
  store double %"V_1_14", double* %".2425"
  %".2427" = getelementptr inbounds double, double* %"V", i64 41
  store double %"V_2_14", double* %".2427"
  %".2429" = getelementptr inbounds double, double* %"OM", i64 39
  store double %"OM_0_14", double* %".2429"
  %".2431" = getelementptr inbounds double, double* %"OM", i64 40
  store double %"OM_1_14", double* %".2431"
  %".2433" = getelementptr inbounds double, double* %"OM", i64 41
  store double %"OM_2_14", double* %".2433"
  %".2435" = getelementptr inbounds double, double* %"R", i64 117
  store double %"W_LAnkSag_00", double* %".2435"
  %".2437" = getelementptr inbounds double, double* %"R", i64 118
  store double %"W_FB_R3_01", double* %".2437"
  %".2439" = getelementptr inbounds double, double* %"R", i64 119
  store double %"W_LAnkSag_02", double* %".2439"
  %".2441" = getelementptr inbounds double, double* %"R", i64 120
  store double %"W_LAnkSag_10", double* %".2441"
  %".2443" = getelementptr inbounds double, double* %"R", i64 121
  store double %"W_FB_R3_11", double* %".2443"
  %".2445" = getelementptr inbounds double, double* %"R", i64 122
  store double %"W_LAnkSag_12", double* %".2445"
  %".2447" = getelementptr inbounds double, double* %"R", i64 123
  store double %"W_LAnkSag_20", double* %".2447"
  %".2449" = getelementptr inbounds double, double* %"R", i64 124
  store double %"W_FB_R3_21", double* %".2449"
  %".2451" = getelementptr inbounds double, double* %"R", i64 125
  store double %"W_LAnkSag_22", double* %".2451"
  %".2453" = getelementptr inbounds double, double* %"P", i64 42
  store double %"PT_l_sole_back_right_x", double* %".2453"
  %".2455" = getelementptr inbounds double, double* %"P", i64 43
  store double %"PT_l_sole_back_right_y", double* %".2455"
  %".2457" = getelementptr inbounds double, double* %"P", i64 44
  store double %"PT_l_sole_back_right_z", double* %".2457"
  %".2459" = getelementptr inbounds double, double* %"V", i64 42
  store double %"V_0_15", double* %".2459"
  %".2461" = getelementptr inbounds double, double* %"V", i64 43
  store double %"V_1_15", double* %".2461"
  %".2463" = getelementptr inbounds double, double* %"V", i64 44
  store double %"V_2_15", double* %".2463"
  %".2465" = getelementptr inbounds double, double* %"OM", i64 42
  store double %"OM_0_15", double* %".2465"
  %".2467" = getelementptr inbounds double, double* %"OM", i64 43
  store double %"OM_1_15", double* %".2467"
  %".2469" = getelementptr inbounds double, double* %"OM", i64 44
  store double %"OM_2_15", double* %".2469"
  %".2471" = getelementptr inbounds double, double* %"R", i64 126
  store double %"W_LAnkSag_00", double* %".2471"
  %".2473" = getelementptr inbounds double, double* %"R", i64 127
  store double %"W_FB_R3_01", double* %".2473"
  %".2475" = getelementptr inbounds double, double* %"R", i64 128
  store double %"W_LAnkSag_02", double* %".2475"
  %".2477" = getelementptr inbounds double, double* %"R", i64 129
  store double %"W_LAnkSag_10", double* %".2477"
  %".2479" = getelementptr inbounds double, double* %"R", i64 130
  store double %"W_FB_R3_11", double* %".2479"
  %".2481" = getelementptr inbounds double, double* %"R", i64 131
  store double %"W_LAnkSag_12", double* %".2481"
  %".2483" = getelementptr inbounds double, double* %"R", i64 132
  store double %"W_LAnkSag_20", double* %".2483"
  %".2485" = getelementptr inbounds double, double* %"R", i64 133
  store double %"W_FB_R3_21", double* %".2485"
  %".2487" = getelementptr inbounds double, double* %"R", i64 134
  store double %"W_LAnkSag_22", double* %".2487"
  %".2489" = getelementptr inbounds double, double* %"P", i64 45
  store double %"PT_l_sole_x", double* %".2489"
  %".2491" = getelementptr inbounds double, double* %"P", i64 46
  store double %"PT_l_sole_y", double* %".2491"
  %".2493" = getelementptr inbounds double, double* %"P", i64 47
  store double %"PT_l_sole_z", double* %".2493"
  %".2495" = getelementptr inbounds double, double* %"V", i64 45
  store double %"V_0_16", double* %".2495"
  %".2497" = getelementptr inbounds double, double* %"V", i64 46
  store double %"V_1_16", double* %".2497"
  %".2499" = getelementptr inbounds double, double* %"V", i64 47
  store double %"V_2_16", double* %".2499"
  %".2501" = getelementptr inbounds double, double* %"OM", i64 45
  store double %"OM_0_16", double* %".2501"
  %".2503" = getelementptr inbounds double, double* %"OM", i64 46
  store double %"OM_1_16", double* %".2503"
  %".2505" = getelementptr inbounds double, double* %"OM", i64 47
  store double %"OM_2_16", double* %".2505"
  %".2507" = getelementptr inbounds double, double* %"R", i64 135
  store double %"W_LAnkSag_00", double* %".2507"
  %".2509" = getelementptr inbounds double, double* %"R", i64 136
  store double %"W_FB_R3_01", double* %".2509"
  %".2511" = getelementptr inbounds double, double* %"R", i64 137
  store double %"W_LAnkSag_02", double* %".2511"
  %".2513" = getelementptr inbounds double, double* %"R", i64 138
  store double %"W_LAnkSag_10", double* %".2513"
  %".2515" = getelementptr inbounds double, double* %"R", i64 139
  store double %"W_FB_R3_11", double* %".2515"
  %".2517" = getelementptr inbounds double, double* %"R", i64 140
  store double %"W_LAnkSag_12", double* %".2517"
  %".2519" = getelementptr inbounds double, double* %"R", i64 141
  store double %"W_LAnkSag_20", double* %".2519"
  %".2521" = getelementptr inbounds double, double* %"R", i64 142
  store double %"W_FB_R3_21", double* %".2521"
  %".2523" = getelementptr inbounds double, double* %"R", i64 143
  store double %"W_LAnkSag_22", double* %".2523"
  %".2525" = getelementptr inbounds double, double* %"P", i64 48
  store double %"PT_l_leg_ft_x", double* %".2525"
  %".2527" = getelementptr inbounds double, double* %"P", i64 49
  store double %"PT_l_leg_ft_y", double* %".2527"
  %".2529" = getelementptr inbounds double, double* %"P", i64 50
  store double %"PT_l_leg_ft_z", double* %".2529"
  %".2531" = getelementptr inbounds double, double* %"V", i64 48
  store double %"V_0_17", double* %".2531"
  %".2533" = getelementptr inbounds double, double* %"V", i64 49
  store double %"V_1_17", double* %".2533"
  %".2535" = getelementptr inbounds double, double* %"V", i64 50
  store double %"V_2_17", double* %".2535"
  %".2537" = getelementptr inbounds double, double* %"OM", i64 48
  store double %"OM_0_17", double* %".2537"
  %".2539" = getelementptr inbounds double, double* %"OM", i64 49
  store double %"OM_1_17", double* %".2539"
  %".2541" = getelementptr inbounds double, double* %"OM", i64 50
  store double %"OM_2_17", double* %".2541"
  %".2543" = getelementptr inbounds double, double* %"R", i64 144
  store double %"W_LAnkSag_00", double* %".2543"
  %".2545" = getelementptr inbounds double, double* %"R", i64 145
  store double %"W_FB_R3_01", double* %".2545"
  %".2547" = getelementptr inbounds double, double* %"R", i64 146
  store double %"W_LAnkSag_02", double* %".2547"
  %".2549" = getelementptr inbounds double, double* %"R", i64 147
  store double %"W_LAnkSag_10", double* %".2549"
  %".2551" = getelementptr inbounds double, double* %"R", i64 148
  store double %"W_FB_R3_11", double* %".2551"
  %".2553" = getelementptr inbounds double, double* %"R", i64 149
  store double %"W_LAnkSag_12", double* %".2553"
  %".2555" = getelementptr inbounds double, double* %"R", i64 150
  store double %"W_LAnkSag_20", double* %".2555"
  %".2557" = getelementptr inbounds double, double* %"R", i64 151
  store double %"W_FB_R3_21", double* %".2557"
  %".2559" = getelementptr inbounds double, double* %"R", i64 152
  store double %"W_LAnkSag_22", double* %".2559"
  %".2561" = getelementptr inbounds double, double* %"P", i64 51
  store double %"P_LAnkSag_x", double* %".2561"
  %".2563" = getelementptr inbounds double, double* %"P", i64 52
  store double %"P_LAnkSag_y", double* %".2563"
  %".2565" = getelementptr inbounds double, double* %"P", i64 53
  store double %"P_LAnkSag_z", double* %".2565"
  %".2567" = getelementptr inbounds double, double* %"V", i64 51
  store double %"V_0_18", double* %".2567"
  %".2569" = getelementptr inbounds double, double* %"V", i64 52
  store double %"V_1_18", double* %".2569"
  %".2571" = getelementptr inbounds double, double* %"V", i64 53
  store double %"V_2_18", double* %".2571"
  %".2573" = getelementptr inbounds double, double* %"OM", i64 51
  store double %"OM_0_18", double* %".2573"
  %".2575" = getelementptr inbounds double, double* %"OM", i64 52
  store double %"OM_1_18", double* %".2575"
  %".2577" = getelementptr inbounds double, double* %"OM", i64 53
  store double %"OM_2_18", double* %".2577"
  %".2579" = getelementptr inbounds double, double* %"R", i64 153
  store double %"W_LAnkSag_00", double* %".2579"
  %".2581" = getelementptr inbounds double, double* %"R", i64 154
  store double %"W_FB_R3_01", double* %".2581"
  %".2583" = getelementptr inbounds double, double* %"R", i64 155
  store double %"W_LAnkSag_02", double* %".2583"
  %".2585" = getelementptr inbounds double, double* %"R", i64 156
  store double %"W_LAnkSag_10", double* %".2585"
  %".2587" = getelementptr inbounds double, double* %"R", i64 157
  store double %"W_FB_R3_11", double* %".2587"
  %".2589" = getelementptr inbounds double, double* %"R", i64 158
  store double %"W_LAnkSag_12", double* %".2589"
  %".2591" = getelementptr inbounds double, double* %"R", i64 159
  store double %"W_LAnkSag_20", double* %".2591"
  %".2593" = getelementptr inbounds double, double* %"R", i64 160
  store double %"W_FB_R3_21", double* %".2593"
  %".2595" = getelementptr inbounds double, double* %"R", i64 161
  store double %"W_LAnkSag_22", double* %".2595"
  %".2597" = getelementptr inbounds double, double* %"P", i64 54
  store double %"PT_r_hip_x", double* %".2597"
  %".2599" = getelementptr inbounds double, double* %"P", i64 55
  store double %"PT_r_hip_y", double* %".2599"
  %".2601" = getelementptr inbounds double, double* %"P", i64 56
  store double %"PT_r_hip_z", double* %".2601"
  %".2603" = getelementptr inbounds double, double* %"V", i64 54
  store double %"V_0_19", double* %".2603"
  %".2605" = getelementptr inbounds double, double* %"V", i64 55
  store double %"V_1_19", double* %".2605"
  %".2607" = getelementptr inbounds double, double* %"V", i64 56
  store double %"V_2_19", double* %".2607"
  %".2609" = getelementptr inbounds double, double* %"OM", i64 54
  store double %"OM_0_19", double* %".2609"
  %".2611" = getelementptr inbounds double, double* %"OM", i64 55
  store double %"OM_1_19", double* %".2611"
  %".2613" = getelementptr inbounds double, double* %"OM", i64 56
  store double %"OM_2_19", double* %".2613"
  %".2615" = getelementptr inbounds double, double* %"R", i64 162
  store double %"W_RHipSag_00", double* %".2615"
  %".2617" = getelementptr inbounds double, double* %"R", i64 163
  store double %"W_FB_R3_01", double* %".2617"
  %".2619" = getelementptr inbounds double, double* %"R", i64 164
  store double %"W_RHipSag_02", double* %".2619"
  %".2621" = getelementptr inbounds double, double* %"R", i64 165
  store double %"W_RHipSag_10", double* %".2621"
  %".2623" = getelementptr inbounds double, double* %"R", i64 166
  store double %"W_FB_R3_11", double* %".2623"
  %".2625" = getelementptr inbounds double, double* %"R", i64 167
  store double %"W_RHipSag_12", double* %".2625"
  %".2627" = getelementptr inbounds double, double* %"R", i64 168
  store double %"W_RHipSag_20", double* %".2627"
  %".2629" = getelementptr inbounds double, double* %"R", i64 169
  store double %"W_FB_R3_21", double* %".2629"
  %".2631" = getelementptr inbounds double, double* %"R", i64 170
  store double %"W_RHipSag_22", double* %".2631"
  %".2633" = getelementptr inbounds double, double* %"P", i64 57
  store double %"PT_l_hip_x", double* %".2633"
  %".2635" = getelementptr inbounds double, double* %"P", i64 58
  store double %"PT_l_hip_y", double* %".2635"
  %".2637" = getelementptr inbounds double, double* %"P", i64 59
  store double %"PT_l_hip_z", double* %".2637"
  %".2639" = getelementptr inbounds double, double* %"V", i64 57
  store double %"V_0_20", double* %".2639"
  %".2641" = getelementptr inbounds double, double* %"V", i64 58
  store double %"V_1_20", double* %".2641"
  %".2643" = getelementptr inbounds double, double* %"V", i64 59
  store double %"V_2_20", double* %".2643"
  %".2645" = getelementptr inbounds double, double* %"OM", i64 57
  store double %"OM_0_20", double* %".2645"
  %".2647" = getelementptr inbounds double, double* %"OM", i64 58
  store double %"OM_1_20", double* %".2647"
  %".2649" = getelementptr inbounds double, double* %"OM", i64 59
  store double %"OM_2_20", double* %".2649"
  %".2651" = getelementptr inbounds double, double* %"R", i64 171
  store double %"W_LHipSag_00", double* %".2651"
  %".2653" = getelementptr inbounds double, double* %"R", i64 172
  store double %"W_FB_R3_01", double* %".2653"
  %".2655" = getelementptr inbounds double, double* %"R", i64 173
  store double %"W_LHipSag_02", double* %".2655"
  %".2657" = getelementptr inbounds double, double* %"R", i64 174
  store double %"W_LHipSag_10", double* %".2657"
  %".2659" = getelementptr inbounds double, double* %"R", i64 175
  store double %"W_FB_R3_11", double* %".2659"
  %".2661" = getelementptr inbounds double, double* %"R", i64 176
  store double %"W_LHipSag_12", double* %".2661"
  %".2663" = getelementptr inbounds double, double* %"R", i64 177
  store double %"W_LHipSag_20", double* %".2663"
  %".2665" = getelementptr inbounds double, double* %"R", i64 178
  store double %"W_FB_R3_21", double* %".2665"
  %".2667" = getelementptr inbounds double, double* %"R", i64 179
  store double %"W_LHipSag_22", double* %".2667"
  %".2669" = getelementptr inbounds double, double* %"P", i64 60
  store double %"q_FB_T1", double* %".2669"
  %".2671" = getelementptr inbounds double, double* %"P", i64 61
  store double %"q_FB_T2", double* %".2671"
  %".2673" = getelementptr inbounds double, double* %"P", i64 62
  store double %"q_FB_T3", double* %".2673"
  %".2675" = getelementptr inbounds double, double* %"V", i64 60
  store double %"V_0_21", double* %".2675"
  %".2677" = getelementptr inbounds double, double* %"V", i64 61
  store double %"V_1_21", double* %".2677"
  %".2679" = getelementptr inbounds double, double* %"V", i64 62
  store double %"V_2_21", double* %".2679"
  %".2681" = getelementptr inbounds double, double* %"OM", i64 60
  store double %"OM_0_21", double* %".2681"
  %".2683" = getelementptr inbounds double, double* %"OM", i64 61
  store double %"OM_1_21", double* %".2683"
  %".2685" = getelementptr inbounds double, double* %"OM", i64 62
  store double %"OM_2_21", double* %".2685"
  %".2687" = getelementptr inbounds double, double* %"R", i64 180
  store double %"W_FB_R3_00", double* %".2687"
  %".2689" = getelementptr inbounds double, double* %"R", i64 181
  store double %"W_FB_R3_01", double* %".2689"
  %".2691" = getelementptr inbounds double, double* %"R", i64 182
  store double %"S_FB_R2", double* %".2691"
  %".2693" = getelementptr inbounds double, double* %"R", i64 183
  store double %"W_FB_R3_10", double* %".2693"
  %".2695" = getelementptr inbounds double, double* %"R", i64 184
  store double %"W_FB_R3_11", double* %".2695"
  %".2697" = getelementptr inbounds double, double* %"R", i64 185
  store double %"W_FB_R2_12", double* %".2697"
  %".2699" = getelementptr inbounds double, double* %"R", i64 186
  store double %"W_FB_R3_20", double* %".2699"
  %".2701" = getelementptr inbounds double, double* %"R", i64 187
  store double %"W_FB_R3_21", double* %".2701"
  %".2703" = getelementptr inbounds double, double* %"R", i64 188
  store double %"W_FB_R2_22", double* %".2703"
  %".2705" = getelementptr inbounds double, double* %"P", i64 63
  store double %"PT_imu_x", double* %".2705"
  %".2707" = getelementptr inbounds double, double* %"P", i64 64
  store double %"PT_imu_y", double* %".2707"
  %".2709" = getelementptr inbounds double, double* %"P", i64 65
  store double %"PT_imu_z", double* %".2709"
  %".2711" = getelementptr inbounds double, double* %"V", i64 63
  store double %"V_0_22", double* %".2711"
  %".2713" = getelementptr inbounds double, double* %"V", i64 64
  store double %"V_1_22", double* %".2713"
  %".2715" = getelementptr inbounds double, double* %"V", i64 65
  store double %"V_2_22", double* %".2715"
  %".2717" = getelementptr inbounds double, double* %"OM", i64 63
  store double %"OM_0_22", double* %".2717"
  %".2719" = getelementptr inbounds double, double* %"OM", i64 64
  store double %"OM_1_22", double* %".2719"
  %".2721" = getelementptr inbounds double, double* %"OM", i64 65
  store double %"OM_2_22", double* %".2721"
  %".2723" = getelementptr inbounds double, double* %"R", i64 189
  store double %"W_FB_R3_01", double* %".2723"
  %".2725" = getelementptr inbounds double, double* %"R", i64 190
  store double %"S_FB_R2", double* %".2725"
  %".2727" = getelementptr inbounds double, double* %"R", i64 191
  store double %"W_FB_R3_00", double* %".2727"
  %".2729" = getelementptr inbounds double, double* %"R", i64 192
  store double %"W_FB_R3_11", double* %".2729"
  %".2731" = getelementptr inbounds double, double* %"R", i64 193
  store double %"W_FB_R2_12", double* %".2731"
  %".2733" = getelementptr inbounds double, double* %"R", i64 194
  store double %"W_FB_R3_10", double* %".2733"
  %".2735" = getelementptr inbounds double, double* %"R", i64 195
  store double %"W_FB_R3_21", double* %".2735"
  %".2737" = getelementptr inbounds double, double* %"R", i64 196
  store double %"W_FB_R2_22", double* %".2737"
  %".2739" = getelementptr inbounds double, double* %"R", i64 197
  store double %"W_FB_R3_20", double* %".2739"
  %".2741" = getelementptr inbounds double, double* %"P", i64 66
  store double %"PT_trunk_com_x", double* %".2741"
  %".2743" = getelementptr inbounds double, double* %"P", i64 67
  store double %"PT_trunk_com_y", double* %".2743"
  %".2745" = getelementptr inbounds double, double* %"P", i64 68
  store double %"PT_trunk_com_z", double* %".2745"
  %".2747" = getelementptr inbounds double, double* %"V", i64 66
  store double %"V_0_23", double* %".2747"
  %".2749" = getelementptr inbounds double, double* %"V", i64 67
  store double %"V_1_23", double* %".2749"
  %".2751" = getelementptr inbounds double, double* %"V", i64 68
  store double %"V_2_23", double* %".2751"
  %".2753" = getelementptr inbounds double, double* %"OM", i64 66
  store double %"OM_0_23", double* %".2753"
  %".2755" = getelementptr inbounds double, double* %"OM", i64 67
  store double %"OM_1_23", double* %".2755"
  %".2757" = getelementptr inbounds double, double* %"OM", i64 68
  store double %"OM_2_23", double* %".2757"
  %".2759" = getelementptr inbounds double, double* %"R", i64 198
  store double %"W_FB_R3_00", double* %".2759"
  %".2761" = getelementptr inbounds double, double* %"R", i64 199
  store double %"W_FB_R3_01", double* %".2761"
  %".2763" = getelementptr inbounds double, double* %"R", i64 200
  store double %"S_FB_R2", double* %".2763"
  %".2765" = getelementptr inbounds double, double* %"R", i64 201
  store double %"W_FB_R3_10", double* %".2765"
  %".2767" = getelementptr inbounds double, double* %"R", i64 202
  store double %"W_FB_R3_11", double* %".2767"
  %".2769" = getelementptr inbounds double, double* %"R", i64 203
  store double %"W_FB_R2_12", double* %".2769"
  %".2771" = getelementptr inbounds double, double* %"R", i64 204
  store double %"W_FB_R3_20", double* %".2771"
  %".2773" = getelementptr inbounds double, double* %"R", i64 205
  store double %"W_FB_R3_21", double* %".2773"
  %".2775" = getelementptr inbounds double, double* %"R", i64 206
  store double %"W_FB_R2_22", double* %".2775"
  %".2777" = getelementptr inbounds double, double* %"P", i64 69
  store double %"PT_r_neck_x", double* %".2777"
  %".2779" = getelementptr inbounds double, double* %"P", i64 70
  store double %"PT_r_neck_y", double* %".2779"
  %".2781" = getelementptr inbounds double, double* %"P", i64 71
  store double %"PT_r_neck_z", double* %".2781"
  %".2783" = getelementptr inbounds double, double* %"V", i64 69
  store double %"V_0_24", double* %".2783"
  %".2785" = getelementptr inbounds double, double* %"V", i64 70
  store double %"V_1_24", double* %".2785"
  %".2787" = getelementptr inbounds double, double* %"V", i64 71
  store double %"V_2_24", double* %".2787"
  %".2789" = getelementptr inbounds double, double* %"OM", i64 69
  store double %"OM_0_24", double* %".2789"
  %".2791" = getelementptr inbounds double, double* %"OM", i64 70
  store double %"OM_1_24", double* %".2791"
  %".2793" = getelementptr inbounds double, double* %"OM", i64 71
  store double %"OM_2_24", double* %".2793"
  %".2795" = getelementptr inbounds double, double* %"R", i64 207
  store double %"W_FB_R3_00", double* %".2795"
  %".2797" = getelementptr inbounds double, double* %"R", i64 208
  store double %"W_FB_R3_01", double* %".2797"
  %".2799" = getelementptr inbounds double, double* %"R", i64 209
  store double %"S_FB_R2", double* %".2799"
  %".2801" = getelementptr inbounds double, double* %"R", i64 210
  store double %"W_FB_R3_10", double* %".2801"
  %".2803" = getelementptr inbounds double, double* %"R", i64 211
  store double %"W_FB_R3_11", double* %".2803"
  %".2805" = getelementptr inbounds double, double* %"R", i64 212
  store double %"W_FB_R2_12", double* %".2805"
  %".2807" = getelementptr inbounds double, double* %"R", i64 213
  store double %"W_FB_R3_20", double* %".2807"
  %".2809" = getelementptr inbounds double, double* %"R", i64 214
  store double %"W_FB_R3_21", double* %".2809"
  %".2811" = getelementptr inbounds double, double* %"R", i64 215
  store double %"W_FB_R2_22", double* %".2811"
  %".2813" = getelementptr inbounds double, double* %"P", i64 72
  store double %"PT_l_neck_x", double* %".2813"
  %".2815" = getelementptr inbounds double, double* %"P", i64 73
  store double %"PT_l_neck_y", double* %".2815"
  %".2817" = getelementptr inbounds double, double* %"P", i64 74
  store double %"PT_l_neck_z", double* %".2817"
  %".2819" = getelementptr inbounds double, double* %"V", i64 72
  store double %"V_0_25", double* %".2819"
  %".2821" = getelementptr inbounds double, double* %"V", i64 73
  store double %"V_1_25", double* %".2821"
  %".2823" = getelementptr inbounds double, double* %"V", i64 74
  store double %"V_2_25", double* %".2823"
  %".2825" = getelementptr inbounds double, double* %"OM", i64 72
  store double %"OM_0_25", double* %".2825"
  %".2827" = getelementptr inbounds double, double* %"OM", i64 73
  store double %"OM_1_25", double* %".2827"
  %".2829" = getelementptr inbounds double, double* %"OM", i64 74
  store double %"OM_2_25", double* %".2829"
  %".2831" = getelementptr inbounds double, double* %"R", i64 216
  store double %"W_FB_R3_00", double* %".2831"
  %".2833" = getelementptr inbounds double, double* %"R", i64 217
  store double %"W_FB_R3_01", double* %".2833"
  %".2835" = getelementptr inbounds double, double* %"R", i64 218
  store double %"S_FB_R2", double* %".2835"
  %".2837" = getelementptr inbounds double, double* %"R", i64 219
  store double %"W_FB_R3_10", double* %".2837"
  %".2839" = getelementptr inbounds double, double* %"R", i64 220
  store double %"W_FB_R3_11", double* %".2839"
  %".2841" = getelementptr inbounds double, double* %"R", i64 221
  store double %"W_FB_R2_12", double* %".2841"
  %".2843" = getelementptr inbounds double, double* %"R", i64 222
  store double %"W_FB_R3_20", double* %".2843"
  %".2845" = getelementptr inbounds double, double* %"R", i64 223
  store double %"W_FB_R3_21", double* %".2845"
  %".2847" = getelementptr inbounds double, double* %"R", i64 224
  store double %"W_FB_R2_22", double* %".2847"
  %".2849" = getelementptr inbounds double, double* %"P", i64 75
  store double %"dpt_r_rope_fixed_x", double* %".2849"
  %".2851" = getelementptr inbounds double, double* %"P", i64 76
  store double %"dpt_r_rope_fixed_y", double* %".2851"
  %".2853" = getelementptr inbounds double, double* %"P", i64 77
  store double %"dpt_r_rope_fixed_z", double* %".2853"
  %".2855" = getelementptr inbounds double, double* %"V", i64 75
  store double              0x0, double* %".2855"
  %".2857" = getelementptr inbounds double, double* %"V", i64 76
  store double              0x0, double* %".2857"
  %".2859" = getelementptr inbounds double, double* %"V", i64 77
  store double              0x0, double* %".2859"
  %".2861" = getelementptr inbounds double, double* %"OM", i64 75
  store double              0x0, double* %".2861"
  %".2863" = getelementptr inbounds double, double* %"OM", i64 76
  store double              0x0, double* %".2863"
  %".2865" = getelementptr inbounds double, double* %"OM", i64 77
  store double              0x0, double* %".2865"
  %".2867" = getelementptr inbounds double, double* %"R", i64 225
  store double 0x3ff0000000000000, double* %".2867"
  %".2869" = getelementptr inbounds double, double* %"R", i64 226
  store double              0x0, double* %".2869"
  %".2871" = getelementptr inbounds double, double* %"R", i64 227
  store double              0x0, double* %".2871"
  %".2873" = getelementptr inbounds double, double* %"R", i64 228
  store double              0x0, double* %".2873"
  %".2875" = getelementptr inbounds double, double* %"R", i64 229
  store double 0x3ff0000000000000, double* %".2875"
  %".2877" = getelementptr inbounds double, double* %"R", i64 230
  store double              0x0, double* %".2877"
  %".2879" = getelementptr inbounds double, double* %"R", i64 231
  store double              0x0, double* %".2879"
  %".2881" = getelementptr inbounds double, double* %"R", i64 232
  store double              0x0, double* %".2881"
  %".2883" = getelementptr inbounds double, double* %"R", i64 233
  store double 0x3ff0000000000000, double* %".2883"
  %".2885" = getelementptr inbounds double, double* %"P", i64 78
  store double %"dpt_l_rope_fixed_x", double* %".2885"
  %".2887" = getelementptr inbounds double, double* %"P", i64 79
  store double %"dpt_l_rope_fixed_y", double* %".2887"
  %".2889" = getelementptr inbounds double, double* %"P", i64 80
  store double %"dpt_l_rope_fixed_z", double* %".2889"
  %".2891" = getelementptr inbounds double, double* %"V", i64 78
  store double              0x0, double* %".2891"
  %".2893" = getelementptr inbounds double, double* %"V", i64 79
  store double              0x0, double* %".2893"
  %".2895" = getelementptr inbounds double, double* %"V", i64 80
  store double              0x0, double* %".2895"
  %".2897" = getelementptr inbounds double, double* %"OM", i64 78
  store double              0x0, double* %".2897"
  %".2899" = getelementptr inbounds double, double* %"OM", i64 79
  store double              0x0, double* %".2899"
  %".2901" = getelementptr inbounds double, double* %"OM", i64 80
  store double              0x0, double* %".2901"
  %".2903" = getelementptr inbounds double, double* %"R", i64 234
  store double 0x3ff0000000000000, double* %".2903"
  %".2905" = getelementptr inbounds double, double* %"R", i64 235
  store double              0x0, double* %".2905"
  %".2907" = getelementptr inbounds double, double* %"R", i64 236
  store double              0x0, double* %".2907"
  %".2909" = getelementptr inbounds double, double* %"R", i64 237
  store double              0x0, double* %".2909"
  %".2911" = getelementptr inbounds double, double* %"R", i64 238
  store double 0x3ff0000000000000, double* %".2911"
  %".2913" = getelementptr inbounds double, double* %"R", i64 239
  store double              0x0, double* %".2913"
  %".2915" = getelementptr inbounds double, double* %"R", i64 240
  store double              0x0, double* %".2915"
  %".2917" = getelementptr inbounds double, double* %"R", i64 241
  store double              0x0, double* %".2917"
  %".2919" = getelementptr inbounds double, double* %"R", i64 242
  store double 0x3ff0000000000000, double* %".2919"
  ret void
}
