; ModuleID = "mbs_human_walker_mass_matrix_994de440e71ff8fb"
target triple = "unknown-unknown-unknown"
target datalayout = ""

define void @"mbs_human_walker_mass_matrix_994de440e71ff8fb"(double* noalias %"q", double* noalias %"trig", double* noalias %"params", double* noalias %"M") noinline nounwind
{
entry:
  %".6" = bitcast double* %"M" to i8*
  call void @"llvm.memset.p0i8.i64"(i8* %".6", i8 0, i64 648, i1 0)
  %".8" = getelementptr inbounds double, double* %"params", i64 81
  %"m_l_foot" = load double, double* %".8"
  %".10" = getelementptr inbounds double, double* %"params", i64 68
  %"m_l_shank" = load double, double* %".10"
  %"MC_LKneeSag" = fadd double %"m_l_foot", %"m_l_shank"
  %".13" = getelementptr inbounds double, double* %"params", i64 55
  %"m_l_thigh" = load double, double* %".13"
  %"MC_LHipSag" = fadd double %"MC_LKneeSag", %"m_l_thigh"
  %".16" = getelementptr inbounds double, double* %"params", i64 42
  %"m_r_foot" = load double, double* %".16"
  %".18" = getelementptr inbounds double, double* %"params", i64 29
  %"m_r_shank" = load double, double* %".18"
  %"MC_RKneeSag" = fadd double %"m_r_foot", %"m_r_shank"
  %".21" = getelementptr inbounds double, double* %"params", i64 16
  %"m_r_thigh" = load double, double* %".21"
  %"MC_RHipSag" = fadd double %"MC_RKneeSag", %"m_r_thigh"
  %".24" = fadd double %"MC_LHipSag", %"MC_RHipSag"
  %".25" = getelementptr inbounds double, double* %"params", i64 3
  %"m_HAT" = load double, double* %".25"
  %"MC_FB_R2" = fadd double %".24", %"m_HAT"
  %".28" = getelementptr inbounds double, double* %"params", i64 88
  %"In_l_foot_yy" = load double, double* %".28"
  %".30" = getelementptr inbounds double, double* %"params", i64 82
  %"l_l_foot_x" = load double, double* %".30"
  %".32" = fmul double %"m_l_foot", %"l_l_foot_x"
  %".33" = fmul double %".32", %"l_l_foot_x"
  %"JC_LAnkSag_11" = fadd double %"In_l_foot_yy", %".33"
  %"HC_LAnkSag_x" = fmul double %"l_l_foot_x", %"m_l_foot"
  %".36" = fsub double 0x8000000000000000, %"HC_LAnkSag_x"
  %".37" = getelementptr inbounds double, double* %"trig", i64 8
  %"S_LAnkSag" = load double, double* %".37"
  %"RH_LAnkSag_z" = fmul double %".36", %"S_LAnkSag"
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
  %".56" = getelementptr inbounds double, double* %"trig", i64 17
  %"C_LAnkSag" = load double, double* %".56"
  %"RH_LAnkSag_x" = fmul double %"C_LAnkSag", %"HC_LAnkSag_x"
  %".59" = fmul double %"d_l_foot_z", %"m_l_foot"
  %".60" = fadd double %"RH_LAnkSag_z", %".59"
  %".61" = fmul double %"l_l_shank_z", %"m_l_shank"
  %"HC_LKneeSag_z" = fadd double %".60", %".61"
  %".63" = getelementptr inbounds double, double* %"trig", i64 16
  %"C_LKneeSag" = load double, double* %".63"
  %".65" = fmul double %"C_LKneeSag", %"HC_LKneeSag_z"
  %".66" = getelementptr inbounds double, double* %"trig", i64 7
  %"S_LKneeSag" = load double, double* %".66"
  %".68" = fmul double %"RH_LAnkSag_x", %"S_LKneeSag"
  %"RH_LKneeSag_z" = fsub double %".65", %".68"
  %".70" = getelementptr inbounds double, double* %"params", i64 62
  %"In_l_thigh_yy" = load double, double* %".70"
  %".72" = fadd double %"In_l_thigh_yy", %"JC_LKneeSag_11"
  %".73" = getelementptr inbounds double, double* %"params", i64 67
  %"d_l_shank_z" = load double, double* %".73"
  %".75" = fmul double %"MC_LKneeSag", %"d_l_shank_z"
  %".76" = fmul double %".75", %"d_l_shank_z"
  %".77" = fadd double %".72", %".76"
  %".78" = getelementptr inbounds double, double* %"params", i64 58
  %"l_l_thigh_z" = load double, double* %".78"
  %".80" = fmul double %"m_l_thigh", %"l_l_thigh_z"
  %".81" = fmul double %".80", %"l_l_thigh_z"
  %".82" = fadd double %".77", %".81"
  %".83" = fmul double 0x4000000000000000, %"RH_LKneeSag_z"
  %".84" = fmul double %".83", %"d_l_shank_z"
  %"JC_LHipSag_11" = fadd double %".82", %".84"
  %".86" = getelementptr inbounds double, double* %"params", i64 49
  %"In_r_foot_yy" = load double, double* %".86"
  %".88" = getelementptr inbounds double, double* %"params", i64 43
  %"l_r_foot_x" = load double, double* %".88"
  %".90" = fmul double %"m_r_foot", %"l_r_foot_x"
  %".91" = fmul double %".90", %"l_r_foot_x"
  %"JC_RAnkSag_11" = fadd double %"In_r_foot_yy", %".91"
  %"HC_RAnkSag_x" = fmul double %"l_r_foot_x", %"m_r_foot"
  %".94" = fsub double 0x8000000000000000, %"HC_RAnkSag_x"
  %".95" = getelementptr inbounds double, double* %"trig", i64 5
  %"S_RAnkSag" = load double, double* %".95"
  %"RH_RAnkSag_z" = fmul double %".94", %"S_RAnkSag"
  %".98" = getelementptr inbounds double, double* %"params", i64 36
  %"In_r_shank_yy" = load double, double* %".98"
  %".100" = fadd double %"In_r_shank_yy", %"JC_RAnkSag_11"
  %".101" = getelementptr inbounds double, double* %"params", i64 41
  %"d_r_foot_z" = load double, double* %".101"
  %".103" = fmul double %"m_r_foot", %"d_r_foot_z"
  %".104" = fmul double %".103", %"d_r_foot_z"
  %".105" = fadd double %".100", %".104"
  %".106" = getelementptr inbounds double, double* %"params", i64 32
  %"l_r_shank_z" = load double, double* %".106"
  %".108" = fmul double %"m_r_shank", %"l_r_shank_z"
  %".109" = fmul double %".108", %"l_r_shank_z"
  %".110" = fadd double %".105", %".109"
  %".111" = fmul double 0x4000000000000000, %"RH_RAnkSag_z"
  %".112" = fmul double %".111", %"d_r_foot_z"
  %"JC_RKneeSag_11" = fadd double %".110", %".112"
  %".114" = getelementptr inbounds double, double* %"trig", i64 14
  %"C_RAnkSag" = load double, double* %".114"
  %"RH_RAnkSag_x" = fmul double %"C_RAnkSag", %"HC_RAnkSag_x"
  %".117" = fmul double %"d_r_foot_z", %"m_r_foot"
  %".118" = fadd double %"RH_RAnkSag_z", %".117"
  %".119" = fmul double %"l_r_shank_z", %"m_r_shank"
  %"HC_RKneeSag_z" = fadd double %".118", %".119"
  %".121" = getelementptr inbounds double, double* %"trig", i64 13
  %"C_RKneeSag" = load double, double* %".121"
  %".123" = fmul double %"C_RKneeSag", %"HC_RKneeSag_z"
  %".124" = getelementptr inbounds double, double* %"trig", i64 4
  %"S_RKneeSag" = load double, double* %".124"
  %".126" = fmul double %"RH_RAnkSag_x", %"S_RKneeSag"
  %"RH_RKneeSag_z" = fsub double %".123", %".126"
  %".128" = getelementptr inbounds double, double* %"params", i64 23
  %"In_r_thigh_yy" = load double, double* %".128"
  %".130" = fadd double %"In_r_thigh_yy", %"JC_RKneeSag_11"
  %".131" = getelementptr inbounds double, double* %"params", i64 28
  %"d_r_shank_z" = load double, double* %".131"
  %".133" = fmul double %"MC_RKneeSag", %"d_r_shank_z"
  %".134" = fmul double %".133", %"d_r_shank_z"
  %".135" = fadd double %".130", %".134"
  %".136" = getelementptr inbounds double, double* %"params", i64 19
  %"l_r_thigh_z" = load double, double* %".136"
  %".138" = fmul double %"m_r_thigh", %"l_r_thigh_z"
  %".139" = fmul double %".138", %"l_r_thigh_z"
  %".140" = fadd double %".135", %".139"
  %".141" = fmul double 0x4000000000000000, %"RH_RKneeSag_z"
  %".142" = fmul double %".141", %"d_r_shank_z"
  %"JC_RHipSag_11" = fadd double %".140", %".142"
  %".144" = getelementptr inbounds double, double* %"params", i64 10
  %"In_HAT_yy" = load double, double* %".144"
  %".146" = fadd double %"In_HAT_yy", %"JC_LHipSag_11"
  %".147" = fadd double %".146", %"JC_RHipSag_11"
  %".148" = getelementptr inbounds double, double* %"params", i64 6
  %"l_HAT_z" = load double, double* %".148"
  %".150" = fmul double %"m_HAT", %"l_HAT_z"
  %".151" = fmul double %".150", %"l_HAT_z"
  %"JC_FB_R2_11" = fadd double %".147", %".151"
  %".153" = fmul double %"C_RKneeSag", %"RH_RAnkSag_x"
  %".154" = fmul double %"HC_RKneeSag_z", %"S_RKneeSag"
  %"RH_RKneeSag_x" = fadd double %".153", %".154"
  %".156" = fmul double %"MC_RKneeSag", %"d_r_shank_z"
  %".157" = fadd double %"RH_RKneeSag_z", %".156"
  %".158" = fmul double %"l_r_thigh_z", %"m_r_thigh"
  %"HC_RHipSag_z" = fadd double %".157", %".158"
  %".160" = getelementptr inbounds double, double* %"trig", i64 12
  %"C_RHipSag" = load double, double* %".160"
  %".162" = fmul double %"C_RHipSag", %"RH_RKneeSag_x"
  %".163" = getelementptr inbounds double, double* %"trig", i64 3
  %"S_RHipSag" = load double, double* %".163"
  %".165" = fmul double %"HC_RHipSag_z", %"S_RHipSag"
  %"RH_RHipSag_x" = fadd double %".162", %".165"
  %".167" = fmul double %"C_LKneeSag", %"RH_LAnkSag_x"
  %".168" = fmul double %"HC_LKneeSag_z", %"S_LKneeSag"
  %"RH_LKneeSag_x" = fadd double %".167", %".168"
  %".170" = fmul double %"MC_LKneeSag", %"d_l_shank_z"
  %".171" = fadd double %"RH_LKneeSag_z", %".170"
  %".172" = fmul double %"l_l_thigh_z", %"m_l_thigh"
  %"HC_LHipSag_z" = fadd double %".171", %".172"
  %".174" = getelementptr inbounds double, double* %"trig", i64 15
  %"C_LHipSag" = load double, double* %".174"
  %".176" = fmul double %"C_LHipSag", %"RH_LKneeSag_x"
  %".177" = getelementptr inbounds double, double* %"trig", i64 6
  %"S_LHipSag" = load double, double* %".177"
  %".179" = fmul double %"HC_LHipSag_z", %"S_LHipSag"
  %"RH_LHipSag_x" = fadd double %".176", %".179"
  %"HC_FB_R2_x" = fadd double %"RH_LHipSag_x", %"RH_RHipSag_x"
  %".182" = fmul double %"C_RHipSag", %"HC_RHipSag_z"
  %".183" = fmul double %"RH_RKneeSag_x", %"S_RHipSag"
  %"RH_RHipSag_z" = fsub double %".182", %".183"
  %".185" = fmul double %"C_LHipSag", %"HC_LHipSag_z"
  %".186" = fmul double %"RH_LKneeSag_x", %"S_LHipSag"
  %"RH_LHipSag_z" = fsub double %".185", %".186"
  %".188" = fadd double %"RH_LHipSag_z", %"RH_RHipSag_z"
  %".189" = fmul double %"l_HAT_z", %"m_HAT"
  %"HC_FB_R2_z" = fadd double %".188", %".189"
  %".191" = getelementptr inbounds double, double* %"trig", i64 11
  %"C_FB_R2" = load double, double* %".191"
  %".193" = fsub double 0x8000000000000000, %"C_FB_R2"
  %".194" = fmul double %".193", %"HC_FB_R2_x"
  %".195" = getelementptr inbounds double, double* %"trig", i64 2
  %"S_FB_R2" = load double, double* %".195"
  %".197" = fmul double %"HC_FB_R2_z", %"S_FB_R2"
  %"PF_FB_R2_FB_R2_z" = fsub double %".194", %".197"
  %".199" = fmul double %"C_FB_R2", %"HC_FB_R2_z"
  %".200" = fmul double %"HC_FB_R2_x", %"S_FB_R2"
  %"PF_FB_R2_FB_R2_x" = fsub double %".199", %".200"
  %".202" = fmul double %"C_RHipSag", %"HC_RHipSag_z"
  %".203" = fmul double %"RH_RKneeSag_x", %"S_RHipSag"
  %"PF_RHipSag_RHipSag_x" = fsub double %".202", %".203"
  %".205" = fsub double 0x8000000000000000, %"C_RHipSag"
  %".206" = fmul double %".205", %"RH_RKneeSag_x"
  %".207" = fmul double %"HC_RHipSag_z", %"S_RHipSag"
  %"PF_RHipSag_RHipSag_z" = fsub double %".206", %".207"
  %".209" = fmul double %"C_FB_R2", %"PF_RHipSag_RHipSag_z"
  %".210" = fmul double %"PF_RHipSag_RHipSag_x", %"S_FB_R2"
  %"PF_RHipSag_FB_R2_z" = fsub double %".209", %".210"
  %".212" = fmul double %"C_FB_R2", %"PF_RHipSag_RHipSag_x"
  %".213" = fmul double %"PF_RHipSag_RHipSag_z", %"S_FB_R2"
  %"PF_RHipSag_FB_R2_x" = fadd double %".212", %".213"
  %".215" = fmul double %"C_RKneeSag", %"HC_RKneeSag_z"
  %".216" = fmul double %"RH_RAnkSag_x", %"S_RKneeSag"
  %"PF_RKneeSag_RKneeSag_x" = fsub double %".215", %".216"
  %".218" = fmul double %"PF_RKneeSag_RKneeSag_x", %"d_r_shank_z"
  %"LF_RKneeSag_RKneeSag_y" = fadd double %"JC_RKneeSag_11", %".218"
  %".220" = fsub double 0x8000000000000000, %"C_RKneeSag"
  %".221" = fmul double %".220", %"RH_RAnkSag_x"
  %".222" = fmul double %"HC_RKneeSag_z", %"S_RKneeSag"
  %"PF_RKneeSag_RKneeSag_z" = fsub double %".221", %".222"
  %".224" = fmul double %"C_RHipSag", %"PF_RKneeSag_RKneeSag_x"
  %".225" = fmul double %"PF_RKneeSag_RKneeSag_z", %"S_RHipSag"
  %"PF_RKneeSag_RHipSag_x" = fadd double %".224", %".225"
  %".227" = fmul double %"C_RHipSag", %"PF_RKneeSag_RKneeSag_z"
  %".228" = fmul double %"PF_RKneeSag_RKneeSag_x", %"S_RHipSag"
  %"PF_RKneeSag_RHipSag_z" = fsub double %".227", %".228"
  %".230" = fmul double %"C_FB_R2", %"PF_RKneeSag_RHipSag_z"
  %".231" = fmul double %"PF_RKneeSag_RHipSag_x", %"S_FB_R2"
  %"PF_RKneeSag_FB_R2_z" = fsub double %".230", %".231"
  %".233" = fmul double %"C_FB_R2", %"PF_RKneeSag_RHipSag_x"
  %".234" = fmul double %"PF_RKneeSag_RHipSag_z", %"S_FB_R2"
  %"PF_RKneeSag_FB_R2_x" = fadd double %".233", %".234"
  %".236" = fsub double 0x8000000000000000, %"HC_RAnkSag_x"
  %"PF_RAnkSag_RAnkSag_x" = fmul double %".236", %"S_RAnkSag"
  %".238" = fmul double %"PF_RAnkSag_RAnkSag_x", %"d_r_foot_z"
  %"LF_RAnkSag_RAnkSag_y" = fadd double %"JC_RAnkSag_11", %".238"
  %".240" = fsub double 0x8000000000000000, %"C_RAnkSag"
  %"PF_RAnkSag_RAnkSag_z" = fmul double %".240", %"HC_RAnkSag_x"
  %".242" = fmul double %"C_RKneeSag", %"PF_RAnkSag_RAnkSag_x"
  %".243" = fmul double %"PF_RAnkSag_RAnkSag_z", %"S_RKneeSag"
  %"PF_RAnkSag_RKneeSag_x" = fadd double %".242", %".243"
  %".245" = fmul double %"PF_RAnkSag_RKneeSag_x", %"d_r_shank_z"
  %"LF_RAnkSag_RKneeSag_y" = fadd double %"LF_RAnkSag_RAnkSag_y", %".245"
  %".247" = fmul double %"C_RKneeSag", %"PF_RAnkSag_RAnkSag_z"
  %".248" = fmul double %"PF_RAnkSag_RAnkSag_x", %"S_RKneeSag"
  %"PF_RAnkSag_RKneeSag_z" = fsub double %".247", %".248"
  %".250" = fmul double %"C_RHipSag", %"PF_RAnkSag_RKneeSag_x"
  %".251" = fmul double %"PF_RAnkSag_RKneeSag_z", %"S_RHipSag"
  %"PF_RAnkSag_RHipSag_x" = fadd double %".250", %".251"
  %".253" = fmul double %"C_RHipSag", %"PF_RAnkSag_RKneeSag_z"
  %".254" = fmul double %"PF_RAnkSag_RKneeSag_x", %"S_RHipSag"
  %"PF_RAnkSag_RHipSag_z" = fsub double %".253", %".254"
  %".256" = fmul double %"C_FB_R2", %"PF_RAnkSag_RHipSag_z"
  %".257" = fmul double %"PF_RAnkSag_RHipSag_x", %"S_FB_R2"
  %"PF_RAnkSag_FB_R2_z" = fsub double %".256", %".257"
  %".259" = fmul double %"C_FB_R2", %"PF_RAnkSag_RHipSag_x"
  %".260" = fmul double %"PF_RAnkSag_RHipSag_z", %"S_FB_R2"
  %"PF_RAnkSag_FB_R2_x" = fadd double %".259", %".260"
  %".262" = fmul double %"C_LHipSag", %"HC_LHipSag_z"
  %".263" = fmul double %"RH_LKneeSag_x", %"S_LHipSag"
  %"PF_LHipSag_LHipSag_x" = fsub double %".262", %".263"
  %".265" = fsub double 0x8000000000000000, %"C_LHipSag"
  %".266" = fmul double %".265", %"RH_LKneeSag_x"
  %".267" = fmul double %"HC_LHipSag_z", %"S_LHipSag"
  %"PF_LHipSag_LHipSag_z" = fsub double %".266", %".267"
  %".269" = fmul double %"C_FB_R2", %"PF_LHipSag_LHipSag_z"
  %".270" = fmul double %"PF_LHipSag_LHipSag_x", %"S_FB_R2"
  %"PF_LHipSag_FB_R2_z" = fsub double %".269", %".270"
  %".272" = fmul double %"C_FB_R2", %"PF_LHipSag_LHipSag_x"
  %".273" = fmul double %"PF_LHipSag_LHipSag_z", %"S_FB_R2"
  %"PF_LHipSag_FB_R2_x" = fadd double %".272", %".273"
  %".275" = fmul double %"C_LKneeSag", %"HC_LKneeSag_z"
  %".276" = fmul double %"RH_LAnkSag_x", %"S_LKneeSag"
  %"PF_LKneeSag_LKneeSag_x" = fsub double %".275", %".276"
  %".278" = fmul double %"PF_LKneeSag_LKneeSag_x", %"d_l_shank_z"
  %"LF_LKneeSag_LKneeSag_y" = fadd double %"JC_LKneeSag_11", %".278"
  %".280" = fsub double 0x8000000000000000, %"C_LKneeSag"
  %".281" = fmul double %".280", %"RH_LAnkSag_x"
  %".282" = fmul double %"HC_LKneeSag_z", %"S_LKneeSag"
  %"PF_LKneeSag_LKneeSag_z" = fsub double %".281", %".282"
  %".284" = fmul double %"C_LHipSag", %"PF_LKneeSag_LKneeSag_x"
  %".285" = fmul double %"PF_LKneeSag_LKneeSag_z", %"S_LHipSag"
  %"PF_LKneeSag_LHipSag_x" = fadd double %".284", %".285"
  %".287" = fmul double %"C_LHipSag", %"PF_LKneeSag_LKneeSag_z"
  %".288" = fmul double %"PF_LKneeSag_LKneeSag_x", %"S_LHipSag"
  %"PF_LKneeSag_LHipSag_z" = fsub double %".287", %".288"
  %".290" = fmul double %"C_FB_R2", %"PF_LKneeSag_LHipSag_z"
  %".291" = fmul double %"PF_LKneeSag_LHipSag_x", %"S_FB_R2"
  %"PF_LKneeSag_FB_R2_z" = fsub double %".290", %".291"
  %".293" = fmul double %"C_FB_R2", %"PF_LKneeSag_LHipSag_x"
  %".294" = fmul double %"PF_LKneeSag_LHipSag_z", %"S_FB_R2"
  %"PF_LKneeSag_FB_R2_x" = fadd double %".293", %".294"
  %".296" = fsub double 0x8000000000000000, %"HC_LAnkSag_x"
  %"PF_LAnkSag_LAnkSag_x" = fmul double %".296", %"S_LAnkSag"
  %".298" = fmul double %"PF_LAnkSag_LAnkSag_x", %"d_l_foot_z"
  %"LF_LAnkSag_LAnkSag_y" = fadd double %"JC_LAnkSag_11", %".298"
  %".300" = fsub double 0x8000000000000000, %"C_LAnkSag"
  %"PF_LAnkSag_LAnkSag_z" = fmul double %".300", %"HC_LAnkSag_x"
  %".302" = fmul double %"C_LKneeSag", %"PF_LAnkSag_LAnkSag_x"
  %".303" = fmul double %"PF_LAnkSag_LAnkSag_z", %"S_LKneeSag"
  %"PF_LAnkSag_LKneeSag_x" = fadd double %".302", %".303"
  %".305" = fmul double %"PF_LAnkSag_LKneeSag_x", %"d_l_shank_z"
  %"LF_LAnkSag_LKneeSag_y" = fadd double %"LF_LAnkSag_LAnkSag_y", %".305"
  %".307" = fmul double %"C_LKneeSag", %"PF_LAnkSag_LAnkSag_z"
  %".308" = fmul double %"PF_LAnkSag_LAnkSag_x", %"S_LKneeSag"
  %"PF_LAnkSag_LKneeSag_z" = fsub double %".307", %".308"
  %".310" = fmul double %"C_LHipSag", %"PF_LAnkSag_LKneeSag_x"
  %".311" = fmul double %"PF_LAnkSag_LKneeSag_z", %"S_LHipSag"
  %"PF_LAnkSag_LHipSag_x" = fadd double %".310", %".311"
  %".313" = fmul double %"C_LHipSag", %"PF_LAnkSag_LKneeSag_z"
  %".314" = fmul double %"PF_LAnkSag_LKneeSag_x", %"S_LHipSag"
  %"PF_LAnkSag_LHipSag_z" = fsub double %".313", %".314"
  %".316" = fmul double %"C_FB_R2", %"PF_LAnkSag_LHipSag_z"
  %".317" = fmul double %"PF_LAnkSag_LHipSag_x", %"S_FB_R2"
  %"PF_LAnkSag_FB_R2_z" = fsub double %".316", %".317"
  %".319" = fmul double %"C_FB_R2", %"PF_LAnkSag_LHipSag_x"
  %".320" = fmul double %"PF_LAnkSag_LHipSag_z", %"S_FB_R2"
  %"PF_LAnkSag_FB_R2_x" = fadd double %".319", %".320"
  %".322" = getelementptr inbounds double, double* %"M", i64 0
  store double %"MC_FB_R2", double* %".322"
  %".324" = getelementptr inbounds double, double* %"M", i64 10
  store double %"MC_FB_R2", double* %".324"
  %".326" = getelementptr inbounds double, double* %"M", i64 20
  store double %"JC_FB_R2_11", double* %".326"
  %".328" = getelementptr inbounds double, double* %"M", i64 19
  store double %"PF_FB_R2_FB_R2_z", double* %".328"
  %".330" = getelementptr inbounds double, double* %"M", i64 18
  store double %"PF_FB_R2_FB_R2_x", double* %".330"
  %".332" = getelementptr inbounds double, double* %"M", i64 30
  store double %"JC_RHipSag_11", double* %".332"
  %".334" = getelementptr inbounds double, double* %"M", i64 29
  store double %"JC_RHipSag_11", double* %".334"
  %".336" = getelementptr inbounds double, double* %"M", i64 28
  store double %"PF_RHipSag_FB_R2_z", double* %".336"
  %".338" = getelementptr inbounds double, double* %"M", i64 27
  store double %"PF_RHipSag_FB_R2_x", double* %".338"
  %".340" = getelementptr inbounds double, double* %"M", i64 40
  store double %"JC_RKneeSag_11", double* %".340"
  %".342" = getelementptr inbounds double, double* %"M", i64 39
  store double %"LF_RKneeSag_RKneeSag_y", double* %".342"
  %".344" = getelementptr inbounds double, double* %"M", i64 38
  store double %"LF_RKneeSag_RKneeSag_y", double* %".344"
  %".346" = getelementptr inbounds double, double* %"M", i64 37
  store double %"PF_RKneeSag_FB_R2_z", double* %".346"
  %".348" = getelementptr inbounds double, double* %"M", i64 36
  store double %"PF_RKneeSag_FB_R2_x", double* %".348"
  %".350" = getelementptr inbounds double, double* %"M", i64 50
  store double %"JC_RAnkSag_11", double* %".350"
  %".352" = getelementptr inbounds double, double* %"M", i64 49
  store double %"LF_RAnkSag_RAnkSag_y", double* %".352"
  %".354" = getelementptr inbounds double, double* %"M", i64 48
  store double %"LF_RAnkSag_RKneeSag_y", double* %".354"
  %".356" = getelementptr inbounds double, double* %"M", i64 47
  store double %"LF_RAnkSag_RKneeSag_y", double* %".356"
  %".358" = getelementptr inbounds double, double* %"M", i64 46
  store double %"PF_RAnkSag_FB_R2_z", double* %".358"
  %".360" = getelementptr inbounds double, double* %"M", i64 45
  store double %"PF_RAnkSag_FB_R2_x", double* %".360"
  %".362" = getelementptr inbounds double, double* %"M", i64 60
  store double %"JC_LHipSag_11", double* %".362"
  %".364" = getelementptr inbounds double, double* %"M", i64 56
  store double %"JC_LHipSag_11", double* %".364"
  %".366" = getelementptr inbounds double, double* %"M", i64 55
  store double %"PF_LHipSag_FB_R2_z", double* %".366"
  %".368" = getelementptr inbounds double, double* %"M", i64 54
  store double %"PF_LHipSag_FB_R2_x", double* %".368"
  %".370" = getelementptr inbounds double, double* %"M", i64 70
  store double %"JC_LKneeSag_11", double* %".370"
  %".372" = getelementptr inbounds double, double* %"M", i64 69
  store double %"LF_LKneeSag_LKneeSag_y", double* %".372"
  %".374" = getelementptr inbounds double, double* %"M", i64 65
  store double %"LF_LKneeSag_LKneeSag_y", double* %".374"
  %".376" = getelementptr inbounds double, double* %"M", i64 64
  store double %"PF_LKneeSag_FB_R2_z", double* %".376"
  %".378" = getelementptr inbounds double, double* %"M", i64 63
  store double %"PF_LKneeSag_FB_R2_x", double* %".378"
  %".380" = getelementptr inbounds double, double* %"M", i64 80
  store double %"JC_LAnkSag_11", double* %".380"
  %".382" = getelementptr inbounds double, double* %"M", i64 79
  store double %"LF_LAnkSag_LAnkSag_y", double* %".382"
  %".384" = getelementptr inbounds double, double* %"M", i64 78
  store double %"LF_LAnkSag_LKneeSag_y", double* %".384"
  %".386" = getelementptr inbounds double, double* %"M", i64 74
  store double %"LF_LAnkSag_LKneeSag_y", double* %".386"
  %".388" = getelementptr inbounds double, double* %"M", i64 73
  store double %"PF_LAnkSag_FB_R2_z", double* %".388"
  %".390" = getelementptr inbounds double, double* %"M", i64 72
  store double %"PF_LAnkSag_FB_R2_x", double* %".390"
  %".392" = getelementptr inbounds double, double* %"M", i64 2
  store double %"PF_FB_R2_FB_R2_x", double* %".392"
  %".394" = getelementptr inbounds double, double* %"M", i64 11
  store double %"PF_FB_R2_FB_R2_z", double* %".394"
  %".396" = getelementptr inbounds double, double* %"M", i64 3
  store double %"PF_RHipSag_FB_R2_x", double* %".396"
  %".398" = getelementptr inbounds double, double* %"M", i64 12
  store double %"PF_RHipSag_FB_R2_z", double* %".398"
  %".400" = getelementptr inbounds double, double* %"M", i64 21
  store double %"JC_RHipSag_11", double* %".400"
  %".402" = getelementptr inbounds double, double* %"M", i64 4
  store double %"PF_RKneeSag_FB_R2_x", double* %".402"
  %".404" = getelementptr inbounds double, double* %"M", i64 13
  store double %"PF_RKneeSag_FB_R2_z", double* %".404"
  %".406" = getelementptr inbounds double, double* %"M", i64 22
  store double %"LF_RKneeSag_RKneeSag_y", double* %".406"
  %".408" = getelementptr inbounds double, double* %"M", i64 31
  store double %"LF_RKneeSag_RKneeSag_y", double* %".408"
  %".410" = getelementptr inbounds double, double* %"M", i64 5
  store double %"PF_RAnkSag_FB_R2_x", double* %".410"
  %".412" = getelementptr inbounds double, double* %"M", i64 14
  store double %"PF_RAnkSag_FB_R2_z", double* %".412"
  %".414" = getelementptr inbounds double, double* %"M", i64 23
  store double %"LF_RAnkSag_RKneeSag_y", double* %".414"
  %".416" = getelementptr inbounds double, double* %"M", i64 32
  store double %"LF_RAnkSag_RKneeSag_y", double* %".416"
  %".418" = getelementptr inbounds double, double* %"M", i64 41
  store double %"LF_RAnkSag_RAnkSag_y", double* %".418"
  %".420" = getelementptr inbounds double, double* %"M", i64 6
  store double %"PF_LHipSag_FB_R2_x", double* %".420"
  %".422" = getelementptr inbounds double, double* %"M", i64 15
  store double %"PF_LHipSag_FB_R2_z", double* %".422"
  %".424" = getelementptr inbounds double, double* %"M", i64 24
  store double %"JC_LHipSag_11", double* %".424"
  %".426" = getelementptr inbounds double, double* %"M", i64 7
  store double %"PF_LKneeSag_FB_R2_x", double* %".426"
  %".428" = getelementptr inbounds double, double* %"M", i64 16
  store double %"PF_LKneeSag_FB_R2_z", double* %".428"
  %".430" = getelementptr inbounds double, double* %"M", i64 25
  store double %"LF_LKneeSag_LKneeSag_y", double* %".430"
  %".432" = getelementptr inbounds double, double* %"M", i64 61
  store double %"LF_LKneeSag_LKneeSag_y", double* %".432"
  %".434" = getelementptr inbounds double, double* %"M", i64 8
  store double %"PF_LAnkSag_FB_R2_x", double* %".434"
  %".436" = getelementptr inbounds double, double* %"M", i64 17
  store double %"PF_LAnkSag_FB_R2_z", double* %".436"
  %".438" = getelementptr inbounds double, double* %"M", i64 26
  store double %"LF_LAnkSag_LKneeSag_y", double* %".438"
  %".440" = getelementptr inbounds double, double* %"M", i64 62
  store double %"LF_LAnkSag_LKneeSag_y", double* %".440"
  %".442" = getelementptr inbounds double, double* %"M", i64 71
  store double %"LF_LAnkSag_LAnkSag_y", double* %".442"
  ret void
}

declare void @"llvm.memset.p0i8.i64"(i8* %".1", i8 %".2", i64 %".3", i1 %".4")
