# Cyc names in the original importer's disambiguator.xml that the household ontology does not
# define (or that were the original's wrong word senses) -> cogito concept; null: not a
# household sense (the statistic is kept under its Cyc name only).
actions:
  AddingSomething: AddingSth
  Adopting-SelectingSomething: SelectingSomething
  EatingAMorsel: Tasting
  Checking-Evaluating: CheckingWhetherConditionObtains
  GettingSomething-HittingAnObject: TakingSomething      # "get the pot": the original chose get.v.19
  SlicingSomething: CuttingInPieces
  FluidFiltrationProcess-Artificial: Draining
  KeepingInACertainState: MaintainingCondition
  AttendingSomething: null
  Indulgence: null
  SkippingAStone: null
  BeingSomething: null
  Needing: null
objects:
  half: HalfPortion
  AcademicQuarter: QuarterPortion                        # "slice in quarters"
  volumeOfObject: Size
  PhysicalAmountSlot: Amount-Quantity
  Sugar-Table: Sugar
  CenterOfGeographicalRegion: CenterOfObject
  AestheticDiscrimination: Taste-Preference
  Pinch: Amount-Quantity
  LevelOfAConstruction: HeatLevel                        # "heat level": the original chose floor.n.02
  WorkingEvent: null
  Artist: null
