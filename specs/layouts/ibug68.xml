<?xml version="1.0" encoding="UTF-8"?>
<!-- The 68-point face layout of iBUG 300-W (also Multi-PIE 68, dlib's shape predictor, OpenFace
  x_0..x_67, CK+ landmark files), as fapkit reads it: for each landmark (0-based index, in file
  order), the MPEG-4 feature point it is, where it is one, and the region (specs/regions.xml)
  whose quadratic map it follows. Every landmark with a region enters that region's fit, not
  only the feature points.

  Sources: the 300-W point definition (C. Sagonas et al., "300 Faces In-The-Wild Challenge:
  database and results", Image and Vision Computing 47, 2016; its figure numbers the points
  1..68, here 0..67), dlib's and OpenFace's 0-based numbering, and the project's notes on
  landmark layouts (which point is which feature point, with the distances that decide the
  approximate ones). Sides are the subject's: 0, 36 and 48 are on the subject's right, the
  image's left.

  fp="..." marks a landmark that is a feature point. Approximate ones (5, 7, 9, 11: jaw angles
  and chin corners on the outline; 19, 24: brow middles) are geometric matches checked on a
  few real faces, not definitions; 50 and 52 are weak matches for the Cupid's bow peaks.
  <derived> feature points are means of landmarks (a lid's or lip's middle between its points at
  one and two thirds); they serve FAP values and pictures and do not enter fits twice.

  Pupils. The layout has none. Each pupil is estimated as the midpoint of its eye's two corners
  (36 and 39, 42 and 45). The corners barely move with expressions; the lids do. An estimate
  that averaged the six eye-contour points would follow the lids: measured by
  tests/test_landmarks_layout.cpp on the default face's eyes (IRISD 10.5 mm, eye 29 mm wide),
  a squint that lowers the upper lids by 3 mm and raises the lower lids by 1.5 mm drops that
  centroid by 0.5 mm, 0.016 half pupil distances, and every normalised point with it; the
  corner midpoint does not move (0 mm). The corner midpoint is not the
  pupil: on the MediaPipe portrait of the corpus it lies 6% of the eye width below the iris
  centre (measured by the same test, square pixels assumed); on fapkit's default face 0.75 mm above and 1 mm medial. That
  static offset is the same in neutral and expressive sets, so it moves no point by itself; it
  shifts the origin of the pupil frame that the tables are expressed in.
-->
<layout version="1" name="ibug68" points="68">
  <pupil fp="3.6" from="36 39"/>  <!-- subject's right eye: outer and inner corner -->
  <pupil fp="3.5" from="42 45"/>  <!-- subject's left eye: inner and outer corner -->

  <landmark index="0" region="10"/>              <!-- right face outline at eye level (contour start); lateral edge of the right cheek -->
  <landmark index="1" region="10"/>              <!-- right outline, cheek level -->
  <landmark index="2" region="10"/>              <!-- right outline, nose level -->
  <landmark index="3" region="10"/>              <!-- right outline above the jaw angle -->
  <landmark index="4" region="10"/>              <!-- right outline just above the jaw angle -->
  <landmark index="5" fp="2.14" region="10"/>    <!-- approx.: outline point at the frontal projection of the right jaw angle (a silhouette point) -->
  <landmark index="6" region="16"/>              <!-- mandible between jaw angle and chin corner; rides with the jaw -->
  <landmark index="7" fp="2.12" region="16"/>    <!-- approx.: contour point next to the chin, right -->
  <landmark index="8" fp="2.1" region="16"/>     <!-- chin bottom on the midline -->
  <landmark index="9" fp="2.11" region="16"/>    <!-- approx.: mirror of 7 -->
  <landmark index="10" region="16"/>             <!-- mirror of 6 -->
  <landmark index="11" fp="2.13" region="11"/>   <!-- approx.: mirror of 5 -->
  <landmark index="12" region="11"/>             <!-- mirror of 4 -->
  <landmark index="13" region="11"/>             <!-- mirror of 3 -->
  <landmark index="14" region="11"/>             <!-- mirror of 2 -->
  <landmark index="15" region="11"/>             <!-- mirror of 1 -->
  <landmark index="16" region="11"/>             <!-- mirror of 0 (contour end) -->
  <landmark index="17" fp="4.6" region="1"/>     <!-- outer end of the right brow -->
  <landmark index="18" region="1"/>              <!-- right brow between outer end and middle -->
  <landmark index="19" fp="4.4" region="1"/>     <!-- approx.: middle of the right brow, its highest point in neutral faces -->
  <landmark index="20" region="1"/>              <!-- right brow between middle and inner end -->
  <landmark index="21" fp="4.2" region="1"/>     <!-- inner end of the right brow -->
  <landmark index="22" fp="4.1" region="2"/>     <!-- inner end of the left brow -->
  <landmark index="23" region="2"/>              <!-- left brow between inner end and middle -->
  <landmark index="24" fp="4.3" region="2"/>     <!-- approx.: middle of the left brow -->
  <landmark index="25" region="2"/>              <!-- left brow between middle and outer end -->
  <landmark index="26" fp="4.5" region="2"/>     <!-- outer end of the left brow -->
  <landmark index="27" region="3"/>              <!-- top of the nasal bridge, level with the upper lids -->
  <landmark index="28" region="3"/>              <!-- nasal ridge -->
  <landmark index="29" region="3"/>              <!-- nasal ridge, about 1 cm above the tip -->
  <landmark index="30" fp="9.3" region="3"/>     <!-- nose tip -->
  <landmark index="31" fp="9.4" region="8"/>     <!-- right end of the nose's bottom edge (not the nostril's outer edge 9.2) -->
  <landmark index="32" region="8"/>              <!-- bottom edge of the nose between 31 and 33 (right nostril base) -->
  <landmark index="33" fp="9.15" region="3"/>    <!-- middle of the nose's bottom edge, on the midline -->
  <landmark index="34" region="9"/>              <!-- mirror of 32 -->
  <landmark index="35" fp="9.5" region="9"/>     <!-- left end of the nose's bottom edge -->
  <landmark index="36" fp="3.12" region="4"/>    <!-- outer corner of the right eye -->
  <landmark index="37" region="4"/>              <!-- right upper lid margin, outer third -->
  <landmark index="38" region="4"/>              <!-- right upper lid margin, inner third -->
  <landmark index="39" fp="3.8" region="4"/>     <!-- inner corner of the right eye -->
  <landmark index="40" region="6"/>              <!-- right lower lid margin, inner third -->
  <landmark index="41" region="6"/>              <!-- right lower lid margin, outer third -->
  <landmark index="42" fp="3.11" region="5"/>    <!-- inner corner of the left eye -->
  <landmark index="43" region="5"/>              <!-- left upper lid margin, inner third -->
  <landmark index="44" region="5"/>              <!-- left upper lid margin, outer third -->
  <landmark index="45" fp="3.7" region="5"/>     <!-- outer corner of the left eye -->
  <landmark index="46" region="7"/>              <!-- left lower lid margin, outer third -->
  <landmark index="47" region="7"/>              <!-- left lower lid margin, inner third -->
  <landmark index="48" fp="8.4" region="14"/>    <!-- right corner of the outer lip contour -->
  <landmark index="49" region="12"/>             <!-- upper outer lip, a third of the way from the right corner to the middle -->
  <landmark index="50" fp="8.9" region="12"/>    <!-- weak: upper outer lip at two thirds, about 5 mm lateral of the Cupid's bow peak -->
  <landmark index="51" fp="8.1" region="12"/>    <!-- middle of the upper lip's outer contour -->
  <landmark index="52" fp="8.10" region="12"/>   <!-- weak: mirror of 50 -->
  <landmark index="53" region="12"/>             <!-- mirror of 49 -->
  <landmark index="54" fp="8.3" region="15"/>    <!-- left corner of the outer lip contour -->
  <landmark index="55" region="13"/>             <!-- lower outer lip, a third of the way from the left corner -->
  <landmark index="56" region="13"/>             <!-- lower outer lip, two thirds from the left corner -->
  <landmark index="57" fp="8.2" region="13"/>    <!-- middle of the lower lip's outer contour -->
  <landmark index="58" region="13"/>             <!-- mirror of 56 -->
  <landmark index="59" region="13"/>             <!-- mirror of 55 -->
  <landmark index="60" fp="2.5" region="14"/>    <!-- right corner of the inner lip contour -->
  <landmark index="61" fp="2.7" region="12"/>    <!-- upper inner lip, the only point between the right corner and the middle -->
  <landmark index="62" fp="2.2" region="12"/>    <!-- middle of the upper lip's inner contour -->
  <landmark index="63" fp="2.6" region="12"/>    <!-- upper inner lip between the middle and the left corner -->
  <landmark index="64" fp="2.4" region="15"/>    <!-- left corner of the inner lip contour -->
  <landmark index="65" fp="2.8" region="13"/>    <!-- lower inner lip between the left corner and the middle -->
  <landmark index="66" fp="2.3" region="13"/>    <!-- middle of the lower lip's inner contour -->
  <landmark index="67" fp="2.9" region="13"/>    <!-- lower inner lip between the middle and the right corner -->

  <!-- The landmarks a pair's sets are aligned on (pupils aligned): what expressions move least.
       The eye corners, the nasal bridge and ridge above the tip, and the outline at eye and cheek
       level, which widen the base for rotation and scale beyond the corners' 4 points. -->
  <rigid from="0 1 15 16 27 28 29 36 39 42 45"/>
  <derived fp="3.2" from="37 38"/>  <!-- right upper lid margin, middle -->
  <derived fp="3.4" from="40 41"/>  <!-- right lower lid margin, middle -->
  <derived fp="3.1" from="43 44"/>  <!-- left upper lid margin, middle -->
  <derived fp="3.3" from="46 47"/>  <!-- left lower lid margin, middle -->
  <derived fp="8.6" from="49 50"/>  <!-- upper outer lip, halfway from the right corner -->
  <derived fp="8.5" from="52 53"/>  <!-- upper outer lip, halfway from the left corner -->
  <derived fp="8.8" from="58 59"/>  <!-- lower outer lip, halfway from the right corner -->
  <derived fp="8.7" from="55 56"/>  <!-- lower outer lip, halfway from the left corner -->
</layout>
