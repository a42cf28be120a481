; ModuleID = "mbs_human_walker_mass_matrix_3285ff681256834f"
target triple = "unknown-unknown-unknown"
target datalayout = ""

define void @"mbs_human_walker_mass_matrix_3285ff681256834f"(double* noalias %"q", double* noalias %"params", double* noalias %"M") noinline nounwind
{
entry:
  %".5" = bitcast double* %"M" to i8*
  call void @"llvm.memset.p0i8.i64"(i8* %".5", i8 0, i64 648, i1 0)
  %".7" = getelementptr inbounds double, double* %"params", i64 81
  %"m_l_foot" = load double, double* %".7"
  %".9" = getelementptr inbounds double, double* %"params", i64 68
  %"m_l_shank" = load double, double* %".9"
  %"MC_LKneeSag" = fadd double %"m_l_foot", %"m_l_shank"
  %".12" = getelementptr inbounds double, double* %"params", i64 55
  %"m_l_thigh" = load double, double* %".12"
  %"MC_LHipSag" = fadd double %"MC_LKneeSag", %"m_l_thigh"
  %".15" = getelementptr inbounds double, double* %"params", i64 42
  %"m_r_foot" = load double, double* %".15"
  %".17" = getelementptr inbounds double, double* %"params", i64 29
  %"m_r_shank" = load double, double* %".17"
  %"MC_RKneeSag" = fadd double %"m_r_foot", %"m_r_shank"
  %".20" = getelementptr inbounds double, double* %"params", i64 16
  %"m_r_thigh" = load double, double* %".20"
  %"MC_RHipSag" = fadd double %"MC_RKneeSag", %"m_r_thigh"
  %".23" = fadd double %"MC_LHipSag", %"MC_RHipSag"
  %".24" = getelementptr inbounds double, double* %"params", i64 3
  %"m_HAT" = load double, double* %".24"
  %"MC_FB_R2" = fadd double %".23", %"m_HAT"
  %".27" = getelementptr inbounds double, double* %"params", i64 88
  %"In_l_foot_yy" = load double, double* %".27"
  %".29" = getelementptr inbounds double, double* %"params", i64 82
  %"l_l_foot_x" = load double, double* %".29"
  %".31" = fmul double %"m_l_foot", %"l_l_foot_x"
  %".32" = fmul double %".31", %"l_l_foot_x"
  %"JC_LAnkSag_11" = fadd double %"In_l_foot_yy", %".32"
  %"HC_LAnkSag_x" = fmul double %"l_l_foot_x", %"m_l_foot"
  %".35" = fsub double 0x8000000000000000, %"HC_LAnkSag_x"
  %".36" = getelementptr inbounds double, double* %"q", i64 8
  %".37" = load double, double* %".36"
  %"S_LAnkSag" = call double @"llvm.sin.f64"(double %".37")
  %"RH_LAnkSag_z" = fmul double %".35", %"S_LAnkSag"
  %".40" = getelementptr inbounds double, double* %"params", i64 75
  %"In_l_shank_yy" = load double, double* %".40"
  %".42" = fadd double %"In_l_shank_yy", %"JC_LAnkSag_11"
  %".43" = getelementptr inbounds double, double* %"params", i64 80
  %"d_l_foot_z" = load double, double* %".43"
  %".45" = fmul double %"m_l_foot", %"d_l_foot_z"
  %".46" = fmul double %".45", %"d_l_foot_z"
  %".47" = fadd double %".42", %".46"
  %".48" = getelementptr inbounds double, double* %"params", i64 71
  %"l_l_shank_z" = load double, double* %".48"
  %".50" = fmul double %"m_l_shank", %"l_l_shank_z"
  %".51" = fmul double %".50", %"l_l_shank_z"
  %".52" = fadd double %".47", %".51"
  %".53" = fmul double 0x4000000000000000, %"RH_LAnkSag_z"
  %".54" = fmul double %".53", %"d_l_foot_z"
  %"JC_LKneeSag_11" = fadd double %".52", %".54"
  %".56" = getelementptr inbounds double, double* %"q", i64 8
  %".57" = load double, double* %".56"
  %"C_LAnkSag" = call double @"llvm.cos.f64"(double %".57")
  %"RH_LAnkSag_x" = fmul double %"C_LAnkSag", %"HC_LAnkSag_x"
  %".60" = fmul double %"d_l_foot_z", %"m_l_foot"
  %".61" = fadd double %"RH_LAnkSag_z", %".60"
  %".62" = fmul double %"l_l_shank_z", %"m_l_shank"
  %"HC_LKneeSag_z" = fadd double %".61", %".62"
  %".64" = getelementptr inbounds double, double* %"q", i64 7
  %".65" = load double, double* %".64"
  %"C_LKneeSag" = call double @"llvm.cos.f64"(double %".65")
  %".67" = fmul double %"C_LKneeSag", %"HC_LKneeSag_z"
  %".68" = getelementptr inbounds double, double* %"q", i64 7
  %".69" = load double, double* %".68"
  %"S_LKneeSag" = call double @"llvm.sin.f64"(double %".69")
  %".71" = fmul double %"RH_LAnkSag_x", %"S_LKneeSag"
  %"RH_LKneeSag_z" = fsub double %".67", %".71"
  %".73" = getelementptr inbounds double, double* %"params", i64 62
  %"In_l_thigh_yy" = load double, double* %".73"
  %".75" = fadd double %"In_l_thigh_yy", %"JC_LKneeSag_11"
  %".76" = getelementptr inbounds double, double* %"params", i64 67
  %"d_l_shank_z" = load double, double* %".76"
  %".78" = fmul double %"MC_LKneeSag", %"d_l_shank_z"
  %".79" = fmul double %".78", %"d_l_shank_z"
  %".80" = fadd double %".75", %".79"
  %".81" = getelementptr inbounds double, double* %"params", i64 58
  %"l_l_thigh_z" = load double, double* %".81"
  %".83" = fmul double %"m_l_thigh", %"l_l_thigh_z"
  %".84" = fmul double %".83", %"l_l_thigh_z"
  %".85" = fadd double %".80", %".84"
  %".86" = fmul double 0x4000000000000000, %"RH_LKneeSag_z"
  %".87" = fmul double %".86", %"d_l_shank_z"
  %"JC_LHipSag_11" = fadd double %".85", %".87"
  %".89" = getelementptr inbounds double, double* %"params", i64 49
  %"In_r_foot_yy" = load double, double* %".89"
  %".91" = getelementptr inbounds double, double* %"params", i64 43
  %"l_r_foot_x" = load double, double* %".91"
  %".93" = fmul double %"m_r_foot", %"l_r_foot_x"
  %".94" = fmul double %".93", %"l_r_foot_x"
  %"JC_RAnkSag_11" = fadd double %"In_r_foot_yy", %".94"
  %"HC_RAnkSag_x" = fmul double %"l_r_foot_x", %"m_r_foot"
  %".97" = fsub double 0x8000000000000000, %"HC_RAnkSag_x"
  %".98" = getelementptr inbounds double, double* %"q", i64 5
  %".99" = load double, double* %".98"
  %"S_RAnkSag" = call double @"llvm.sin.f64"(double %".99")
  %"RH_RAnkSag_z" = fmul double %".97", %"S_RAnkSag"
  %".102" = getelementptr inbounds double, double* %"params", i64 36
  %"In_r_shank_yy" = load double, double* %".102"
  %".104" = fadd double %"In_r_shank_yy", %"JC_RAnkSag_11"
  %".105" = getelementptr inbounds double, double* %"params", i64 41
  %"d_r_foot_z" = load double, double* %".105"
  %".107" = fmul double %"m_r_foot", %"d_r_foot_z"
  %".108" = fmul double %".107", %"d_r_foot_z"
  %".109" = fadd double %".104", %".108"
  %".110" = getelementptr inbounds double, double* %"params", i64 32
  %"l_r_shank_z" = load double, double* %".110"
  %".112" = fmul double %"m_r_shank", %"l_r_shank_z"
  %".113" = fmul double %".112", %"l_r_shank_z"
  %".114" = fadd double %".109", %".113"
  %".115" = fmul double 0x4000000000000000, %"RH_RAnkSag_z"
  %".116" = fmul double %".115", %"d_r_foot_z"
  %"JC_RKneeSag_11" = fadd double %".114", %".116"
  %".118" = getelementptr inbounds double, double* %"q", i64 5
  %".119" = load double, double* %".118"
  %"C_RAnkSag" = call double @"llvm.cos.f64"(double %".119")
  %"RH_RAnkSag_x" = fmul double %"C_RAnkSag", %"HC_RAnkSag_x"
  %".122" = fmul double %"d_r_foot_z", %"m_r_foot"
  %".123" = fadd double %"RH_RAnkSag_z", %".122"
  %".124" = fmul double %"l_r_shank_z", %"m_r_shank"
  %"HC_RKneeSag_z" = fadd double %".123", %".124"
  %".126" = getelementptr inbounds double, double* %"q", i64 4
  %".127" = load double, double* %".126"
  %"C_RKneeSag" = call double @"llvm.cos.f64"(double %".127")
  %".129" = fmul double %"C_RKneeSag", %"HC_RKneeSag_z"
  %".130" = getelementptr inbounds double, double* %"q", i64 4
  %".131" = load double, double* %".130"
  %"S_RKneeSag" = call double @"llvm.sin.f64"(double %".131")
  %".133" = fmul double %"RH_RAnkSag_x", %"S_RKneeSag"
  %"RH_RKneeSag_z" = fsub double %".129", %".133"
  %".135" = getelementptr inbounds double, double* %"params", i64 23
  %"In_r_thigh_yy" = load double, double* %".135"
  %".137" = fadd double %"In_r_thigh_yy", %"JC_RKneeSag_11"
  %".138" = getelementptr inbounds double, double* %"params", i64 28
  %"d_r_shank_z" = load double, double* %".138"
  %".140" = fmul double %"MC_RKneeSag", %"d_r_shank_z"
  %".141" = fmul double %".140", %"d_r_shank_z"
  %".142" = fadd double %".137", %".141"
  %".143" = getelementptr inbounds double, double* %"params", i64 19
  %"l_r_thigh_z" = load double, double* %".143"
  %".145" = fmul double %"m_r_thigh", %"l_r_thigh_z"
  %".146" = fmul double %".145", %"l_r_thigh_z"
  %".147" = fadd double %".142", %".146"
  %".148" = fmul double 0x4000000000000000, %"RH_RKneeSag_z"
  %".149" = fmul double %".148", %"d_r_shank_z"
  %"JC_RHipSag_11" = fadd double %".147", %".149"
  %".151" = getelementptr inbounds double, double* %"params", i64 10
  %"In_HAT_yy" = load double, double* %".151"
  %".153" = fadd double %"In_HAT_yy", %"JC_LHipSag_11"
  %".154" = fadd double %".153", %"JC_RHipSag_11"
  %".155" = getelementptr inbounds double, double* %"params", i64 6
  %"l_HAT_z" = load double, double* %".155"
  %".157" = fmul double %"m_HAT", %"l_HAT_z"
  %".158" = fmul double %".157", %"l_HAT_z"
  %"JC_FB_R2_11" = fadd double %".154", %".158"
  %".160" = fmul double %"C_RKneeSag", %"RH_RAnkSag_x"
  %".161" = fmul double %"HC_RKneeSag_z", %"S_RKneeSag"
  %"RH_RKneeSag_x" = fadd double %".160", %".161"
  %".163" = fmul double %"MC_RKneeSag", %"d_r_shank_z"
  %".164" = fadd double %"RH_RKneeSag_z", %".163"
  %".165" = fmul double %"l_r_thigh_z", %"m_r_thigh"
  %"HC_RHipSag_z" = fadd double %".164", %".165"
  %".167" = getelementptr inbounds double, double* %"q", i64 3
  %".168" = load double, double* %".167"
  %"C_RHipSag" = call double @"llvm.cos.f64"(double %".168")
  %".170" = fmul double %"C_RHipSag", %"RH_RKneeSag_x"
  %".171" = getelementptr inbounds double, double* %"q", i64 3
  %".172" = load double, double* %".171"
  %"S_RHipSag" = call double @"llvm.sin.f64"(double %".172")
  %".174" = fmul double %"HC_RHipSag_z", %"S_RHipSag"
  %"RH_RHipSag_x" = fadd double %".170", %".174"
  %".176" = fmul double %"C_LKneeSag", %"RH_LAnkSag_x"
  %".177" = fmul double %"HC_LKneeSag_z", %"S_LKneeSag"
  %"RH_LKneeSag_x" = fadd double %".176", %".177"
  %".179" = fmul double %"MC_LKneeSag", %"d_l_shank_z"
  %".180" = fadd double %"RH_LKneeSag_z", %".179"
  %".181" = fmul double %"l_l_thigh_z", %"m_l_thigh"
  %"HC_LHipSag_z" = fadd double %".180", %".181"
  %".183" = getelementptr inbounds double, double* %"q", i64 6
  %".184" = load double, double* %".183"
  %"C_LHipSag" = call double @"llvm.cos.f64"(double %".184")
  %".186" = fmul double %"C_LHipSag", %"RH_LKneeSag_x"
  %".187" = getelementptr inbounds double, double* %"q", i64 6
  %".188" = load double, double* %".187"
  %"S_LHipSag" = call double @"llvm.sin.f64"(double %".188")
  %".190" = fmul double %"HC_LHipSag_z", %"S_LHipSag"
  %"RH_LHipSag_x" = fadd double %".186", %".190"
  %"HC_FB_R2_x" = fadd double %"RH_LHipSag_x", %"RH_RHipSag_x"
  %".193" = fmul double %"C_RHipSag", %"HC_RHipSag_z"
  %".194" = fmul double %"RH_RKneeSag_x", %"S_RHipSag"
  %"RH_RHipSag_z" = fsub double %".193", %".194"
  %".196" = fmul double %"C_LHipSag", %"HC_LHipSag_z"
  %".197" = fmul double %"RH_LKneeSag_x", %"S_LHipSag"
  %"RH_LHipSag_z" = fsub double %".196", %".197"
  %".199" = fadd double %"RH_LHipSag_z", %"RH_RHipSag_z"
  %".200" = fmul double %"l_HAT_z", %"m_HAT"
  %"HC_FB_R2_z" = fadd double %".199", %".200"
  %".202" = getelementptr inbounds double, double* %"q", i64 2
  %".203" = load double, double* %".202"
  %"C_FB_R2" = call double @"llvm.cos.f64"(double %".203")
  %".205" = fsub double 0x8000000000000000, %"C_FB_R2"
  %".206" = fmul double %".205", %"HC_FB_R2_x"
  %".207" = getelementptr inbounds double, double* %"q", i64 2
  %".208" = load double, double* %".207"
  %"S_FB_R2" = call double @"llvm.sin.f64"(double %".208")
  %".210" = fmul double %"HC_FB_R2_z", %"S_FB_R2"
  %"PF_FB_R2_FB_R2_z" = fsub double %".206", %".210"
  %".212" = fmul double %"C_FB_R2", %"HC_FB_R2_z"
  %".213" = fmul double %"HC_FB_R2_x", %"S_FB_R2"
  %"PF_FB_R2_FB_R2_x" = fsub double %".212", %".213"
  %".215" = fmul double %"C_RHipSag", %"HC_RHipSag_z"
  %".216" = fmul double %"RH_RKneeSag_x", %"S_RHipSag"
  %"PF_RHipSag_RHipSag_x" = fsub double %".215", %".216"
  %".218" = fsub double 0x8000000000000000, %"C_RHipSag"
  %".219" = fmul double %".218", %"RH_RKneeSag_x"
  %".220" = fmul double %"HC_RHipSag_z", %"S_RHipSag"
  %"PF_RHipSag_RHipSag_z" = fsub double %".219", %".220"
  %".222" = fmul double %"C_FB_R2", %"PF_RHipSag_RHipSag_z"
  %".223" = fmul double %"PF_RHipSag_RHipSag_x", %"S_FB_R2"
  %"PF_RHipSag_FB_R2_z" = fsub double %".222", %".223"
  %".225" = fmul double %"C_FB_R2", %"PF_RHipSag_RHipSag_x"
  %".226" = fmul double %"PF_RHipSag_RHipSag_z", %"S_FB_R2"
  %"PF_RHipSag_FB_R2_x" = fadd double %".225", %".226"
  %".228" = fmul double %"C_RKneeSag", %"HC_RKneeSag_z"
  %".229" = fmul double %"RH_RAnkSag_x", %"S_RKneeSag"
  %"PF_RKneeSag_RKneeSag_x" = fsub double %".228", %".229"
  %".231" = fmul double %"PF_RKneeSag_RKneeSag_x", %"d_r_shank_z"
  %"LF_RKneeSag_RKneeSag_y" = fadd double %"JC_RKneeSag_11", %".231"
  %".233" = fsub double 0x8000000000000000, %"C_RKneeSag"
  %".234" = fmul double %".233", %"RH_RAnkSag_x"
  %".235" = fmul double %"HC_RKneeSag_z", %"S_RKneeSag"
  %"PF_RKneeSag_RKneeSag_z" = fsub double %".234", %".235"
  %".237" = fmul double %"C_RHipSag", %"PF_RKneeSag_RKneeSag_x"
  %".238" = fmul double %"PF_RKneeSag_RKneeSag_z", %"S_RHipSag"
  %"PF_RKneeSag_RHipSag_x" = fadd double %".237", %".238"
  %".240" = fmul double %"C_RHipSag", %"PF_RKneeSag_RKneeSag_z"
  %".241" = fmul double %"PF_RKneeSag_RKneeSag_x", %"S_RHipSag"
  %"PF_RKneeSag_RHipSag_z" = fsub double %".240", %".241"
  %".243" = fmul double %"C_FB_R2", %"PF_RKneeSag_RHipSag_z"
  %".244" = fmul double %"PF_RKneeSag_RHipSag_x", %"S_FB_R2"
  %"PF_RKneeSag_FB_R2_z" = fsub double %".243", %".244"
  %".246" = fmul double %"C_FB_R2", %"PF_RKneeSag_RHipSag_x"
  %".247" = fmul double %"PF_RKneeSag_RHipSag_z", %"S_FB_R2"
  %"PF_RKneeSag_FB_R2_x" = fadd double %".246", %".247"
  %".249" = fsub double 0x8000000000000000, %"HC_RAnkSag_x"
  %"PF_RAnkSag_RAnkSag_x" = fmul double %".249", %"S_RAnkSag"
  %".251" = fmul double %"PF_RAnkSag_RAnkSag_x", %"d_r_foot_z"
  %"LF_RAnkSag_RAnkSag_y" = fadd double %"JC_RAnkSag_11", %".251"
  %".253" = fsub double 0x8000000000000000, %"C_RAnkSag"
  %"PF_RAnkSag_RAnkSag_z" = fmul double %".253", %"HC_RAnkSag_x"
  %".255" = fmul double %"C_RKneeSag", %"PF_RAnkSag_RAnkSag_x"
  %".256" = fmul double %"PF_RAnkSag_RAnkSag_z", %"S_RKneeSag"
  %"PF_RAnkSag_RKneeSag_x" = fadd double %".255", %".256"
  %".258" = fmul double %"PF_RAnkSag_RKneeSag_x", %"d_r_shank_z"
  %"LF_RAnkSag_RKneeSag_y" = fadd double %"LF_RAnkSag_RAnkSag_y", %".258"
  %".260" = fmul double %"C_RKneeSag", %"PF_RAnkSag_RAnkSag_z"
  %".261" = fmul double %"PF_RAnkSag_RAnkSag_x", %"S_RKneeSag"
  %"PF_RAnkSag_RKneeSag_z" = fsub double %".260", %".261"
  %".263" = fmul double %"C_RHipSag", %"PF_RAnkSag_RKneeSag_x"
  %".264" = fmul double %"PF_RAnkSag_RKneeSag_z", %"S_RHipSag"
  %"PF_RAnkSag_RHipSag_x" = fadd double %".263", %".264"
  %".266" = fmul double %"C_RHipSag", %"PF_RAnkSag_RKneeSag_z"
  %".267" = fmul double %"PF_RAnkSag_RKneeSag_x", %"S_RHipSag"
  %"PF_RAnkSag_RHipSag_z" = fsub double %".266", %".267"
  %".269" = fmul double %"C_FB_R2", %"PF_RAnkSag_RHipSag_z"
  %".270" = fmul double %"PF_RAnkSag_RHipSag_x", %"S_FB_R2"
  %"PF_RAnkSag_FB_R2_z" = fsub double %".269", %".270"
  %".272" = fmul double %"C_FB_R2", %"PF_RAnkSag_RHipSag_x"
  %".273" = fmul double %"PF_RAnkSag_RHipSag_z", %"S_FB_R2"
  %"PF_RAnkSag_FB_R2_x" = fadd double %".272", %".273"
  %".275" = fmul double %"C_LHipSag", %"HC_LHipSag_z"
  %".276" = fmul double %"RH_LKneeSag_x", %"S_LHipSag"
  %"PF_LHipSag_LHipSag_x" = fsub double %".275", %".276"
  %".278" = fsub double 0x8000000000000000, %"C_LHipSag"
  %".279" = fmul double %".278", %"RH_LKneeSag_x"
  %".280" = fmul double %"HC_LHipSag_z", %"S_LHipSag"
  %"PF_LHipSag_LHipSag_z" = fsub double %".279", %".280"
  %".282" = fmul double %"C_FB_R2", %"PF_LHipSag_LHipSag_z"
  %".283" = fmul double %"PF_LHipSag_LHipSag_x", %"S_FB_R2"
  %"PF_LHipSag_FB_R2_z" = fsub double %".282", %".283"
  %".285" = fmul double %"C_FB_R2", %"PF_LHipSag_LHipSag_x"
  %".286" = fmul double %"PF_LHipSag_LHipSag_z", %"S_FB_R2"
  %"PF_LHipSag_FB_R2_x" = fadd double %".285", %".286"
  %".288" = fmul double %"C_LKneeSag", %"HC_LKneeSag_z"
  %".289" = fmul double %"RH_LAnkSag_x", %"S_LKneeSag"
  %"PF_LKneeSag_LKneeSag_x" = fsub double %".288", %".289"
  %".291" = fmul double %"PF_LKneeSag_LKneeSag_x", %"d_l_shank_z"
  %"LF_LKneeSag_LKneeSag_y" = fadd double %"JC_LKneeSag_11", %".291"
  %".293" = fsub double 0x8000000000000000, %"C_LKneeSag"
  %".294" = fmul double %".293", %"RH_LAnkSag_x"
  %".295" = fmul double %"HC_LKneeSag_z", %"S_LKneeSag"
  %"PF_LKneeSag_LKneeSag_z" = fsub double %".294", %".295"
  %".297" = fmul double %"C_LHipSag", %"PF_LKneeSag_LKneeSag_x"
  %".298" = fmul double %"PF_LKneeSag_LKneeSag_z", %"S_LHipSag"
  %"PF_LKneeSag_LHipSag_x" = fadd double %".297", %".298"
  %".300" = fmul double %"C_LHipSag", %"PF_LKneeSag_LKneeSag_z"
  %".301" = fmul double %"PF_LKneeSag_LKneeSag_x", %"S_LHipSag"
  %"PF_LKneeSag_LHipSag_z" = fsub double %".300", %".301"
  %".303" = fmul double %"C_FB_R2", %"PF_LKneeSag_LHipSag_z"
  %".304" = fmul double %"PF_LKneeSag_LHipSag_x", %"S_FB_R2"
  %"PF_LKneeSag_FB_R2_z" = fsub double %".303", %".304"
  %".306" = fmul double %"C_FB_R2", %"PF_LKneeSag_LHipSag_x"
  %".307" = fmul double %"PF_LKneeSag_LHipSag_z", %"S_FB_R2"
  %"PF_LKneeSag_FB_R2_x" = fadd double %".306", %".307"
  %".309" = fsub double 0x8000000000000000, %"HC_LAnkSag_x"
  %"PF_LAnkSag_LAnkSag_x" = fmul double %".309", %"S_LAnkSag"
  %".311" = fmul double %"PF_LAnkSag_LAnkSag_x", %"d_l_foot_z"
  %"LF_LAnkSag_LAnkSag_y" = fadd double %"JC_LAnkSag_11", %".311"
  %".313" = fsub double 0x8000000000000000, %"C_LAnkSag"
  %"PF_LAnkSag_LAnkSag_z" = fmul double %".313", %"HC_LAnkSag_x"
  %".315" = fmul double %"C_LKneeSag", %"PF_LAnkSag_LAnkSag_x"
  %".316" = fmul double %"PF_LAnkSag_LAnkSag_z", %"S_LKneeSag"
  %"PF_LAnkSag_LKneeSag_x" = fadd double %".315", %".316"
  %".318" = fmul double %"PF_LAnkSag_LKneeSag_x", %"d_l_shank_z"
  %"LF_LAnkSag_LKneeSag_y" = fadd double %"LF_LAnkSag_LAnkSag_y", %".318"
  %".320" = fmul double %"C_LKneeSag", %"PF_LAnkSag_LAnkSag_z"
  %".321" = fmul double %"PF_LAnkSag_LAnkSag_x", %"S_LKneeSag"
  %"PF_LAnkSag_LKneeSag_z" = fsub double %".320", %".321"
  %".323" = fmul double %"C_LHipSag", %"PF_LAnkSag_LKneeSag_x"
  %".324" = fmul double %"PF_LAnkSag_LKneeSag_z", %"S_LHipSag"
  %"PF_LAnkSag_LHipSag_x" = fadd double %".323", %".324"
  %".326" = fmul double %"C_LHipSag", %"PF_LAnkSag_LKneeSag_z"
  %".327" = fmul double %"PF_LAnkSag_LKneeSag_x", %"S_LHipSag"
  %"PF_LAnkSag_LHipSag_z" = fsub double %".326", %".327"
  %".329" = fmul double %"C_FB_R2", %"PF_LAnkSag_LHipSag_z"
  %".330" = fmul double %"PF_LAnkSag_LHipSag_x", %"S_FB_R2"
  %"PF_LAnkSag_FB_R2_z" = fsub double %".329", %".330"
  %".332" = fmul double %"C_FB_R2", %"PF_LAnkSag_LHipSag_x"
  %".333" = fmul double %"PF_LAnkSag_LHipSag_z", %"S_FB_R2"
  %"PF_LAnkSag_FB_R2_x" = fadd double %".332", %".333"
  %".335" = getelementptr inbounds double, double* %"M", i64 0
  store double %"MC_FB_R2", double* %".335"
  %".337" = getelementptr inbounds double, double* %"M", i64 10
  store double %"MC_FB_R2", double* %".337"
  %".339" = getelementptr inbounds double, double* %"M", i64 20
  store double %"JC_FB_R2_11", double* %".339"
  %".341" = getelementptr inbounds double, double* %"M", i64 19
  store double %"PF_FB_R2_FB_R2_z", double* %".341"
  %".343" = getelementptr inbounds double, double* %"M", i64 18
  store double %"PF_FB_R2_FB_R2_x", double* %".343"
  %".345" = getelementptr inbounds double, double* %"M", i64 30
  store double %"JC_RHipSag_11", double* %".345"
  %".347" = getelementptr inbounds double, double* %"M", i64 29
  store double %"JC_RHipSag_11", double* %".347"
  %".349" = getelementptr inbounds double, double* %"M", i64 28
  store double %"PF_RHipSag_FB_R2_z", double* %".349"
  %".351" = getelementptr inbounds double, double* %"M", i64 27
  store double %"PF_RHipSag_FB_R2_x", double* %".351"
  %".353" = getelementptr inbounds double, double* %"M", i64 40
  store double %"JC_RKneeSag_11", double* %".353"
  %".355" = getelementptr inbounds double, double* %"M", i64 39
  store double %"LF_RKneeSag_RKneeSag_y", double* %".355"
  %".357" = getelementptr inbounds double, double* %"M", i64 38
  store double %"LF_RKneeSag_RKneeSag_y", double* %".357"
  %".359" = getelementptr inbounds double, double* %"M", i64 37
  store double %"PF_RKneeSag_FB_R2_z", double* %".359"
  %".361" = getelementptr inbounds double, double* %"M", i64 36
  store double %"PF_RKneeSag_FB_R2_x", double* %".361"
  %".363" = getelementptr inbounds double, double* %"M", i64 50
  store double %"JC_RAnkSag_11", double* %".363"
  %".365" = getelementptr inbounds double, double* %"M", i64 49
  store double %"LF_RAnkSag_RAnkSag_y", double* %".365"
  %".367" = getelementptr inbounds double, double* %"M", i64 48
  store double %"LF_RAnkSag_RKneeSag_y", double* %".367"
  %".369" = getelementptr inbounds double, double* %"M", i64 47
  store double %"LF_RAnkSag_RKneeSag_y", double* %".369"
  %".371" = getelementptr inbounds double, double* %"M", i64 46
  store double %"PF_RAnkSag_FB_R2_z", double* %".371"
  %".373" = getelementptr inbounds double, double* %"M", i64 45
  store double %"PF_RAnkSag_FB_R2_x", double* %".373"
  %".375" = getelementptr inbounds double, double* %"M", i64 60
  store double %"JC_LHipSag_11", double* %".375"
  %".377" = getelementptr inbounds double, double* %"M", i64 56
  store double %"JC_LHipSag_11", double* %".377"
  %".379" = getelementptr inbounds double, double* %"M", i64 55
  store double %"PF_LHipSag_FB_R2_z", double* %".379"
  %".381" = getelementptr inbounds double, double* %"M", i64 54
  store double %"PF_LHipSag_FB_R2_x", double* %".381"
  %".383" = getelementptr inbounds double, double* %"M", i64 70
  store double %"JC_LKneeSag_11", double* %".383"
  %".385" = getelementptr inbounds double, double* %"M", i64 69
  store double %"LF_LKneeSag_LKneeSag_y", double* %".385"
  %".387" = getelementptr inbounds double, double* %"M", i64 65
  store double %"LF_LKneeSag_LKneeSag_y", double* %".387"
  %".389" = getelementptr inbounds double, double* %"M", i64 64
  store double %"PF_LKneeSag_FB_R2_z", double* %".389"
  %".391" = getelementptr inbounds double, double* %"M", i64 63
  store double %"PF_LKneeSag_FB_R2_x", double* %".391"
  %".393" = getelementptr inbounds double, double* %"M", i64 80
  store double %"JC_LAnkSag_11", double* %".393"
  %".395" = getelementptr inbounds double, double* %"M", i64 79
  store double %"LF_LAnkSag_LAnkSag_y", double* %".395"
  %".397" = getelementptr inbounds double, double* %"M", i64 78
  store double %"LF_LAnkSag_LKneeSag_y", double* %".397"
  %".399" = getelementptr inbounds double, double* %"M", i64 74
  store double %"LF_LAnkSag_LKneeSag_y", double* %".399"
  %".401" = getelementptr inbounds double, double* %"M", i64 73
  store double %"PF_LAnkSag_FB_R2_z", double* %".401"
  %".403" = getelementptr inbounds double, double* %"M", i64 72
  store double %"PF_LAnkSag_FB_R2_x", double* %".403"
  %".405" = getelementptr inbounds double, double* %"M", i64 2
  store double %"PF_FB_R2_FB_R2_x", double* %".405"
  %".407" = getelementptr inbounds double, double* %"M", i64 11
  store double %"PF_FB_R2_FB_R2_z", double* %".407"
  %".409" = getelementptr inbounds double, double* %"M", i64 3
  store double %"PF_RHipSag_FB_R2_x", double* %".409"
  %".411" = getelementptr inbounds double, double* %"M", i64 12
  store double %"PF_RHipSag_FB_R2_z", double* %".411"
  %".413" = getelementptr inbounds double, double* %"M", i64 21
  store double %"JC_RHipSag_11", double* %".413"
  %".415" = getelementptr inbounds double, double* %"M", i64 4
  store double %"PF_RKneeSag_FB_R2_x", double* %".415"
  %".417" = getelementptr inbounds double, double* %"M", i64 13
  store double %"PF_RKneeSag_FB_R2_z", double* %".417"
  %".419" = getelementptr inbounds double, double* %"M", i64 22
  store double %"LF_RKneeSag_RKneeSag_y", double* %".419"
  %".421" = getelementptr inbounds double, double* %"M", i64 31
  store double %"LF_RKneeSag_RKneeSag_y", double* %".421"
  %".423" = getelementptr inbounds double, double* %"M", i64 5
  store double %"PF_RAnkSag_FB_R2_x", double* %".423"
  %".425" = getelementptr inbounds double, double* %"M", i64 14
  store double %"PF_RAnkSag_FB_R2_z", double* %".425"
  %".427" = getelementptr inbounds double, double* %"M", i64 23
  store double %"LF_RAnkSag_RKneeSag_y", double* %".427"
  %".429" = getelementptr inbounds double, double* %"M", i64 32
  store double %"LF_RAnkSag_RKneeSag_y", double* %".429"
  %".431" = getelementptr inbounds double, double* %"M", i64 41
  store double %"LF_RAnkSag_RAnkSag_y", double* %".431"
  %".433" = getelementptr inbounds double, double* %"M", i64 6
  store double %"PF_LHipSag_FB_R2_x", double* %".433"
  %".435" = getelementptr inbounds double, double* %"M", i64 15
  store double %"PF_LHipSag_FB_R2_z", double* %".435"
  %".437" = getelementptr inbounds double, double* %"M", i64 24
  store double %"JC_LHipSag_11", double* %".437"
  %".439" = getelementptr inbounds double, double* %"M", i64 7
  store double %"PF_LKneeSag_FB_R2_x", double* %".439"
  %".441" = getelementptr inbounds double, double* %"M", i64 16
  store double %"PF_LKneeSag_FB_R2_z", double* %".441"
  %".443" = getelementptr inbounds double, double* %"M", i64 25
  store double %"LF_LKneeSag_LKneeSag_y", double* %".443"
  %".445" = getelementptr inbounds double, double* %"M", i64 61
  store double %"LF_LKneeSag_LKneeSag_y", double* %".445"
  %".447" = getelementptr inbounds double, double* %"M", i64 8
  store double %"PF_LAnkSag_FB_R2_x", double* %".447"
  %".449" = getelementptr inbounds double, double* %"M", i64 17
  store double %"PF_LAnkSag_FB_R2_z", double* %".449"
  %".451" = getelementptr inbounds double, double* %"M", i64 26
  store double %"LF_LAnkSag_LKneeSag_y", double* %".451"
  %".453" = getelementptr inbounds double, double* %"M", i64 62
  store double %"LF_LAnkSag_LKneeSag_y", double* %".453"
  %".455" = getelementptr inbounds double, double* %"M", i64 71
  store double %"LF_LAnkSag_LAnkSag_y", double* %".455"
  ret void
}

declare void @"llvm.memset.p0i8.i64"(i8* %".1", i8 %".2", i64 %".3", i1 %".4")

declare double @"llvm.sin.f64"(double %".1")

declare double @"llvm.cos.f64"(double %".1")
