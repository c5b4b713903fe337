# cogito's additions to the KnowRob class tree; tools/build_ontology.py merges them with the
# KnowRob extract into data/household.ttl.  Names follow Cyc's conventions (CamelCase,
# "-Disambiguator" suffix) so they read like the KnowRob/OpenCyc names around them.
#
# classes:        new classes (cogito namespace): name -> [parents...] or {parents, label}
# extra_parents:  additional superclasses of existing KnowRob classes
# household_roots: classes whose subtrees count as household concepts (mapping fallback)
# roles / actions / relations / prepositions / refinements / physical: see the keys' comments

classes:
  # --- markers: what counts as a household concept ------------------------------------------
  HouseholdConcept: {parents: [], label: "household concept"}
  HouseholdObject: {parents: [HouseholdConcept], label: "household object"}
  HouseholdAction: {parents: [HouseholdConcept], label: "household action"}
  HouseholdRegion: {parents: [HouseholdConcept], label: "region of a household object"}
  HouseholdQuantity: {parents: [HouseholdConcept], label: "household amount or setting"}

  # --- vessels, containers, tableware -------------------------------------------------------
  Bottle: [ContainerArtifact]
  Jar: [ContainerArtifact]
  Can-Container: {parents: [PackagingContainerProduct], label: "can, tin"}
  Packet: {parents: [PackagingContainerProduct], label: "packet, package"}
  Carton: {parents: [PackagingContainerProduct], label: "carton"}
  Jug: [ServingVessel]
  HotBeveragePot: {parents: [ServingVessel], label: "pot for a hot drink"}
  Teapot: [HotBeveragePot]
  CoffeePot: [HotBeveragePot]
  Teacup: [Cup]
  SugarBowl: [Bowl-Serving]
  SoupBowl: [Bowl-Eating]
  SaladBowl: [Bowl-Serving]
  SoupPlate: [DinnerPlate]
  DessertPlate: [EatingVessel]
  Tableware: {parents: [Artifact], label: "tableware: dishes and cutlery"}
  SaucePan: {parents: [StoveTopCookingPot], label: "saucepan"}
  Wok: [CookingVessel]
  BakingSheet: {parents: [CookingVessel], label: "baking sheet, cookie sheet"}
  Casserole: [CookingVessel]
  Griddle: [CookingVessel]
  ElectricKettle: [Kettle, ElectricalHouseholdAppliance, HeatingDevice]
  WineGlass: [DrinkingGlass]
  Lid-Pot: {parents: [ContainerLid], label: "lid of a pot"}
  LunchBox: [Box-Container]
  Basket: [ContainerArtifact]
  Bucket: [ContainerArtifact]
  Thermos-Flask: [Thermos]
  IceCubeTray: [Tray]
  DishRack: {parents: [Rack-Holder], label: "dish rack, drying rack"}
  Shelf: [StorageConstruct]

  # --- utensils, tools, appliances ------------------------------------------------------------
  Ladle: [CookingUtensil]
  CuttingBoard: {parents: [FoodOrDrinkPreparationDevice], label: "cutting board, chopping board"}
  Peeler: [CookingUtensil]
  Grater: [CookingUtensil]
  RollingPin: [CookingUtensil]
  Sieve: [StrainerForCooking]
  Funnel: [CookingUtensil]
  Corkscrew: [BottleOpener]
  ChopStick: {parents: [FoodUtensil], label: "chopstick"}
  ServingSpoon: [Spoon]
  MeasuringSpoon: {parents: [Spoon, FoodOrDrinkPreparationDevice], label: "measuring spoon"}
  Straw-Drinking: {parents: [FoodUtensil], label: "drinking straw"}
  OvenMitt: {parents: [TextileArtifact, HandTool], label: "oven mitt, pot holder"}
  Apron: [TextileArtifact]
  DishTowel: [ClothTowel]
  Clock: [PhysicalDevice]
  Timer-Device: {parents: [PhysicalDevice], label: "kitchen timer"}
  ElectricalToaster: {parents: [ElectricalHouseholdAppliance, HeatingDevice], label: "toaster"}
  CookingRange: {parents: [HouseholdAppliance, HeatingDevice, FurniturePiece], label: "stove, cooking range"}
  Blender: [ElectricMixer]
  FoodProcessor: [ElectricMixer]
  Freezer: [RefrigeratedStorageDevice]
  Grill-Cooking: {parents: [HeatingDevice], label: "grill"}
  DetergentTab: {parents: [CleaningSubstance], label: "dishwasher tablet"}
  Detergent: [CleaningSubstance]
  Brush-Cleaning: {parents: [CleaningImplement], label: "brush, scrubbing brush"}
  Dishcloth: [CleaningImplement, TextileArtifact]
  PowerCord: [ElectricalComponent]
  LightSwitch: [Button-ControlDevice]
  Candle: [PhysicalDevice]
  Vase-Flower: [Vase]
  Stool-Seat: {parents: [Person-SupportingFurniture], label: "stool"}
  Bench-Seat: {parents: [Person-SupportingFurniture], label: "bench"}
  Sideboard: [Cabinet-PieceOfFurniture]
  Highchair: [Chair-PieceOfFurniture]
  ArmChair: [Chair-PieceOfFurniture]
  Tablet-Pellet: {parents: [SolidTangibleThing], label: "tablet, small compressed cake"}
  Faucet-Kitchen: [Tap-FlowControlDevice]

  # --- the rest of the home (so how-tos beyond the kitchen still map) -----------------------
  Clothing: {parents: [TextileArtifact], label: "clothing, garment"}
  Blanket: [TextileArtifact]
  Pillow: [TextileArtifact]
  BedLinen: {parents: [TextileArtifact], label: "bed linen, sheets"}
  Carpet: [FloorMat]
  PlumbingFixture: {parents: [Artifact, Fixture-Household], label: "plumbing fixture"}
  Toilet: [PlumbingFixture]
  Shower: [PlumbingFixture]
  Computer: [ElectricalDevice]
  RemoteControl: {parents: [ElectricalDevice], label: "remote control"}
  Radio-Receiver: {parents: [ElectricalDevice], label: "radio"}
  HairDryer: {parents: [ElectricalHouseholdAppliance], label: "hair dryer"}
  CoffeeFilter: {parents: [FoodOrDrinkPreparationDevice, Filter], label: "coffee filter"}
  Newspaper: [Paper-IBO]
  Window-Household: {parents: [PortalCovering], label: "window"}
  Key-Lock: {parents: [HandTool], label: "key"}

  # --- foods and drinks ----------------------------------------------------------------------
  Fruit: {parents: [EdibleFruit], label: "fruit"}
  Apple: [EdibleFruit]
  Banana: [EdibleFruit]
  Orange-Fruit: {parents: [EdibleFruit], label: "orange"}
  Lemon: [EdibleFruit]
  Strawberry: [EdibleFruit]
  Berry: [EdibleFruit]
  Grape: [EdibleFruit]
  Peach: [EdibleFruit]
  Pear: [EdibleFruit]
  Kiwi-Fruit: {parents: [EdibleFruit], label: "kiwi fruit"}
  Melon: [EdibleFruit]
  Vegetable-Food: {parents: [Food], label: "vegetable"}
  Potato: [Vegetable-Food]
  Tomato: [Vegetable-Food]
  Onion: [Vegetable-Food]
  Garlic: [Vegetable-Food]
  Carrot: [Vegetable-Food]
  Cucumber: [Vegetable-Food]
  Lettuce: [Vegetable-Food]
  Pepper-Vegetable: {parents: [Vegetable-Food], label: "bell pepper"}
  Mushroom-Food: {parents: [Vegetable-Food], label: "mushroom"}
  Herb-Food: {parents: [Spice], label: "herb"}
  Pepper-Ground: {parents: [Pepper-TheSpice], label: "ground pepper"}
  Cinnamon: [Spice]
  BrownSugar: [Sugar]
  PowderedSugar: [Sugar]
  Honey: [Food]
  Syrup: [Food, LiquidTangibleThing]
  MapleSyrup: [Syrup]
  Jam: {parents: [Food, Perishable], label: "jam, preserve"}
  Jelly: [Jam]
  PeanutButter: [Food]
  CheeseSpread: [Cheese]
  Margarine: [Food]
  OliveOil: [VegetableOil]
  CookingOil: [VegetableOil]
  Vinegar: [FoodIngredientOnly, LiquidTangibleThing]
  Sauce: [Food, LiquidTangibleThing]
  Ketchup: [Sauce]
  Mustard: [Sauce]
  Mayonnaise: [Sauce]
  Gravy: [Sauce]
  Dressing-Salad: {parents: [Sauce], label: "salad dressing"}
  Flour: {parents: [FoodIngredientOnly, Granular], label: "flour"}
  BakingPowder: [FoodIngredientOnly]
  Yeast: [FoodIngredientOnly]
  Batter: [Dough]
  Oatmeal: [CerealFood]
  Muesli: [BreakfastCereal]
  Toast: [Bread, Toasted]
  Bread-Slice: {parents: [Bread], label: "slice of bread"}
  Bagel: [Bread]
  BreadRoll: [Bread]
  Croissant: [Bread]
  Muffin: [Baked]
  Waffle: [Baked]
  Pie: [Baked]
  Cracker: [SnackFood]
  Chocolate: [Candy]
  Cereal-Bar: {parents: [SnackFood], label: "cereal bar"}
  Egg-Foodstuff: {parents: [Food], label: "egg (food)"}
  FriedEgg: [Egg-Foodstuff, Cooked]
  Omelette: [Egg-Foodstuff, Cooked]
  Ham: [Meat]
  Bacon: [Meat]
  Chicken-Meat: {parents: [Meat], label: "chicken"}
  Beef: [Meat]
  Steak: [Meat]
  Noodle-Soup: {parents: [Soup], label: "noodle soup"}
  Broth: [Soup]
  Stew: [Food]
  Beans-Food: {parents: [MeatOrLegumeFood], label: "beans"}
  Nut-Food: {parents: [Food], label: "nut"}
  Popcorn: [SnackFood]
  IceCube: [Frozen, SolidTangibleThing]
  Ice: [Frozen, SolidTangibleThing]
  TeaBag: {parents: [FoodIngredientOnly], label: "tea bag"}
  TeaLeaves: {parents: [FoodIngredientOnly], label: "tea leaves"}
  CoffeeBeans: {parents: [FoodIngredientOnly], label: "coffee beans, ground coffee, coffee grounds, coffee powder"}
  HotChocolate: [Drink]
  Lemonade: [SoftDrink]
  Smoothie: [Drink]
  OrangeJuice: [Juice]
  Food-Leftovers: {parents: [Food], label: "leftovers"}
  Sweetener: [FoodIngredientOnly]
  Seasoning: [FoodIngredientOnly]
  Cream-Whipping: {parents: [Cream-Dairy], label: "cream"}
  Vapor: {parents: [GaseousTangibleThing], label: "steam, vapor"}
  Content: {parents: [SpatialThing-Localized], label: "contents of a container"}
  Garbage: [SolidTangibleThing]
  Crumbs: [Dirtiness]

  # --- regions and parts of objects ------------------------------------------------------------
  CenterOfObject: {parents: [SurfaceRegion-Tangible], label: "center, middle"}
  CornerOnObject: {parents: [SurfaceRegion-Tangible], label: "corner"}
  EdgeOfObject: {parents: [SurfaceRegion-Tangible], label: "edge, rim"}
  Hole: [Cavity]
  Line-Mark: {parents: [VisibleThing], label: "marked line"}
  Portion: {parents: [PhysicalPartOfObject], label: "portion, part of a whole"}
  HalfPortion: {parents: [Portion], label: "half"}
  QuarterPortion: {parents: [Portion], label: "quarter"}
  PieceOfFood: {parents: [Portion], label: "piece, chunk"}
  Surface-Household: {parents: [FlatPhysicalSurface], label: "surface"}
  Floor-Room: {parents: [FlatPhysicalSurface], label: "floor"}
  Place-Setting: {parents: [SpaceRegion-Empirical], label: "place setting"}
  Seat-Place: {parents: [Place-NonAgent], label: "seat, place at a table"}
  Location-Household: {parents: [Place-NonAgent], label: "place, spot"}
  DiningArea: [SpaceInAHOC]
  Pantry: [StorageRoom]

  # --- quantities, settings, states ------------------------------------------------------------
  Amount-Quantity: {parents: [Quantity], label: "amount"}
  Size: {parents: [SpatialQuantity], label: "size"}
  Temperature: {parents: [MeasurableQuantity], label: "temperature"}
  BoilingPoint: {parents: [Temperature], label: "boil, boiling point"}
  HeatLevel: {parents: [DeviceState], label: "heat level, device setting"}
  HeatSetting-High: {parents: [HeatLevel], label: "high heat"}
  HeatSetting-Medium: {parents: [HeatLevel], label: "medium heat"}
  HeatSetting-Low: {parents: [HeatLevel], label: "low heat"}
  SpeedSetting: {parents: [DeviceState], label: "speed setting of a device (a blender, a mixer, a fan)"}
  Heat: {parents: [HeatSource], label: "heat (of a stove)"}
  Flame: [HeatSource]
  Direction: {parents: [SpatialThing], label: "direction"}
  Taste-Preference: {parents: [Quantity], label: "taste, liking"}

  # --- actions (Cyc names where Cyc has them) --------------------------------------------------
  UsingAnObject: [ActionOnObject]
  SelectingSomething: [PurposefulAction]
  Shaking: [ActionOnObject]
  FollowingInstructions: [PurposefulAction]
  Draining: [RemovingMaterialFromAContainer]
  Tasting: [Perceiving-Voluntary]
  Steeping: [PreparingFoodOrDrink]
  PluggingInAPowerCord: [ActionOnObject]
  UnpluggingAPowerCord: [ActionOnObject]
  LeavingAsIs: [PurposefulAction]
  CoveringSomething: [ActionOnObject]
  UncoveringSomething: [RemovingSomething]
  CausingToBeInACertainCondition: [PurposefulAction]
  MaintainingCondition: [PurposefulAction]
  ArrangingObjects: {parents: [PurposefulAction], label: "arranging objects, setting a table"}
  SettingATable: [ArrangingObjects]
  ClearingATable: [RemovingSomething]
  Garnishment: [AddingSth]
  SprinklingSomething: [AddingSth]
  Seasoning-Food: {parents: [AddingSth], label: "seasoning food"}
  Measuring: [PurposefulAction]
  Peeling: [RemovingSomething, PreparingFoodOrDrink]
  Grating: [CuttingSomething, PreparingFoodOrDrink]
  Mashing: [PreparingFoodOrDrink]
  Whisking: [Stirring-Beating]
  Kneading: [PreparingFoodOrDrink]
  RollingDough: [PreparingFoodOrDrink]
  SqueezingSomething: [ActionOnObject]
  Pressing: [ActionOnObject]
  PressingAButton: [Pressing, ControllingAPhysicalDevice]
  FryingFood: [CookingFood]
  SimmeringFood: [BoilingFood]
  ToastingFood: [CookingFood]
  GrillingFood: [CookingFood]
  RoastingFood: [CookingFood]
  SteamingFood: [CookingFood]
  MeltingFood: [HeatingFood]
  CoolingFood: [CoolingProcess, PreparingFoodOrDrink]
  FreezingFood: [Freezing, PreparingFoodOrDrink]
  Thawing: [Melting]
  Soaking: [PreparingFoodOrDrink]
  Rinsing: [Cleaning]
  Washing: [Cleaning]
  Scrubbing: [Cleaning]
  Wiping: [Cleaning]
  Drying: [RemovingSomething]
  EmptyingAContainer: [RemovingMaterialFromAContainer]
  ThrowingSomethingAway: [RemovingSomething]
  Storing: [PuttingSomethingSomewhere]
  Folding: [ActionOnObject]
  Wrapping: [CoveringSomething]
  Unwrapping: [UncoveringSomething]
  Hanging-Putting: {parents: [PuttingSomethingSomewhere], label: "hanging something up"}
  Dipping: [PuttingSomethingIntoSomething]
  Scooping: [TakingSomething]
  Greasing: [ApplyingStuffToSurface]
  Dividing: [CuttingSomething]
  Replacing: [PuttingSomethingSomewhere]
  Moving: [TransportationEvent]
  HandingOver: {parents: [TransportationEvent], label: "handing something to someone"}
  Preheating: [HeatingProcess]
  Reheating: [HeatingFood]
  CheckingTemperature: [CheckingWhetherConditionObtains]
  Finding: [LookingForSomething]
  Attempting: [PurposefulAction]
  Remembering-Task: {parents: [Remembering], label: "remembering, keeping in mind"}
  Observing: [VisualPerception]
  Repeating: [PurposefulAction]
  Continuing: [PurposefulAction]
  Stopping: [PurposefulAction]
  Sitting: [VoluntaryBodyMovement]
  Standing: [VoluntaryBodyMovement]
  Preparing: [PreparingFoodOrDrink]
  Making: [PreparingFoodOrDrink]
  Watering: {parents: [FluidFlow-Translation], label: "watering (plants)"}
  # --- household verb vocabulary KnowRob lacks (cooking, cleaning, laundry, plant care) ---------
  Spilling: {parents: [FluidFlow-Translation], label: "spilling"}
  RollingSomething: {parents: [ActionOnObject], label: "rolling (dough), rolling out"}
  BroilingFood: [CookingFood]
  PoachingFood: {parents: [BoilingFood], label: "poaching: cooking in simmering liquid"}
  SearingFood: [FryingFood]
  RemovingCoreOrPit: {parents: [RemovingSomething, PreparingFoodOrDrink], label: "coring, pitting, seeding"}
  LockingSomething: [ClosingSomething]
  UnlockingSomething: [OpeningSomething]
  TiltingAnObject: [TurningAnObject]
  Polishing: [Cleaning]
  Dusting: [Cleaning]
  Disinfecting: [Cleaning]
  Ironing: {parents: [ActionOnObject], label: "ironing clothes"}
  SortingObjects: [ArrangingObjects]
  SeparatingSomething: {parents: [ActionOnObject], label: "separating, pulling apart"}
  Counting: [Measuring]
  Planting: {parents: [ActionOnObject], label: "planting, sowing"}
  Repotting: {parents: [ActionOnObject], label: "repotting a plant"}
  Pruning: [CuttingSomething]
  Fertilizing: {parents: [ActionOnObject], label: "fertilizing plants"}
  Digging: [ActionOnObject]
  Weeding: [RemovingSomething]
  Harvesting: [Collecting]
  Packing: [PuttingSomethingSomewhere]
  TouchingSomething: {parents: [ActionOnObject], label: "touching"}
  AttachingSomething: {parents: [ActionOnObject], label: "attaching, fastening, tying"}
  SealingSomething: [ClosingSomething]

  # --- plant care, body parts, wrapping, messes -------------------------------------------------
  PlantPart: {parents: [HouseholdObject], label: "part of a plant: leaf, flower, stem"}
  Leaf-PlantPart: {parents: [PlantPart], label: "leaf"}
  Flower-PlantPart: {parents: [PlantPart], label: "flower, blossom"}
  Stem-PlantPart: {parents: [PlantPart], label: "stem, stalk"}
  Soil: {parents: [Granular], label: "soil, potting soil, earth"}
  Flowerpot: {parents: [ContainerArtifact], label: "flowerpot, plant pot"}
  WateringCan: {parents: [ContainerArtifact], label: "watering can"}
  WindowSill: {parents: [Surface-Household], label: "windowsill"}
  WrappingMaterial: {parents: [HouseholdObject], label: "plastic wrap, aluminium foil, wax paper"}
  Spill: {parents: [Dirtiness], label: "spilled liquid"}
  Root-PlantPart: {parents: [PlantPart], label: "root"}
  Fertilizer: {parents: [HouseholdObject], label: "fertilizer, plant food"}
  Garden: {parents: [Location-Household], label: "garden, flower bed"}
  Drain-Pipe: {parents: [PlumbingFixture], label: "drain, plughole"}
  ClothesHanger: {parents: [HouseholdObject], label: "clothes hanger, coat hanger"}
  Board-FlatPiece: {parents: [HouseholdObject], label: "board: a flat piece of material made for a purpose (cutting, ironing, bread, drain board)"}
  IroningBoard: {parents: [FurniturePiece], label: "ironing board"}
  Press-Device: {parents: [FoodOrDrinkPreparationDevice], label: "press: French press, garlic press, citrus press"}
  FoodPart: {parents: [FoodOrDrinkOrIngredient], label: "part of a food that is often removed: peel, rind, shell, core, pit, crust"}
  PitOrCore-FoodPart: {parents: [FoodPart], label: "the pit, stone or core of a fruit"}
  Topping-Food: {parents: [FoodOrDrinkOrIngredient], label: "topping, frosting, glaze"}
  Thermometer: {parents: [PhysicalDevice], label: "thermometer"}
  Clothesline: {parents: [HouseholdObject], label: "clothesline"}
  Clothespin: {parents: [HouseholdObject], label: "clothespin, clothes peg"}
  GardenTool: {parents: [HouseholdObject], label: "garden tool: sprinkler, hose, trowel"}
  Plunger: {parents: [PhysicalDevice], label: "plunger, piston (of a French press, a pump)"}

  # --- coverage of unseen household text (VirtualHome descriptions, how-tos beyond the kitchen) --
  HouseholdAgent: {parents: [HouseholdConcept], label: "person or pet of a household"}
  DomesticPet: {parents: [EmbodiedAgent], label: "pet, domestic animal"}
  HouseCat: {parents: [DomesticPet], label: "cat"}
  Dog: {parents: [DomesticPet], label: "dog"}
  Tooth: {parents: [AnimalBodyPart], label: "tooth, teeth"}
  Hair-AnimalBodyPart: {parents: [AnimalBodyPart], label: "hair"}
  Garage: [RoomInAConstruction]
  ComputerKeyboard: {parents: [ElectricalDevice], label: "keyboard"}
  ComputerMouse: {parents: [ElectricalDevice], label: "computer mouse"}
  Battery: [ElectricalComponent]
  Charger-Electrical: {parents: [ElectricalDevice], label: "charger"}
  Fan-Device: {parents: [ElectricalHouseholdAppliance], label: "fan, ceiling fan"}
  SpaceHeater: {parents: [ElectricalHouseholdAppliance, HeatingDevice], label: "heater, radiator"}
  AirConditioner: {parents: [ElectricalHouseholdAppliance, CoolingDevice], label: "air conditioner"}
  Thermostat: {parents: [ControlDevice], label: "thermostat"}
  Filter: {parents: [PhysicalDevice], label: "filter"}
  Hook: {parents: [PhysicalDevice], label: "hook, peg for hanging things"}
  Fastener: {parents: [PhysicalDevice], label: "screw, nail, bolt, nut, fastener"}
  Sealant: {parents: [HouseholdObject], label: "caulk, sealant, grout, spackle, putty, filler"}
  Vehicle-Household: {parents: [HouseholdObject], label: "bicycle, car"}
  Covering-Protective: {parents: [HouseholdObject], label: "a cover that protects or closes something: a tap cover, a printer cover, a car hood, a cover plate"}
  Fuel-Household: {parents: [LiquidTangibleThing], label: "petrol, gasoline, lamp oil, fuel"}
  Cord-Flexible: {parents: [String-Cord], label: "a cord, a line, a rope, a lace"}
  ElectricalConnector: {parents: [ElectricalComponent], label: "a connector, a terminal, a plug of a power cable"}
  Strip-Piece: {parents: [ShapedPiece], label: "a strip or a tab of material: tape, fabric, plastic"}
  Frame-Structure: {parents: [PartOfABuilding], label: "a window frame, a door frame"}
  Shop-Retail: {parents: [RetailStore], label: "a petrol station, a pharmacy, a dry cleaner"}
  Ground-Slope: {parents: [Ground-Outdoors], label: "a slope, a bank, a path"}
  Mattress: [FurniturePiece]
  Picture: {parents: [HouseholdObject], label: "picture, painting, photograph, poster"}
  Decoration: {parents: [HouseholdObject], label: "decoration, ornament"}
  Comb: [PersonalHygieneProduct]
  Razor: [PersonalHygieneProduct]
  Polish-Substance: {parents: [CleaningSubstance], label: "polish, wax for furniture, floors or shoes"}
  Porch: {parents: [Location-Household], label: "porch, patio, deck"}
  WettingSomething: {parents: [ActionOnObject], label: "wetting, moistening"}
  PiercingSomething: {parents: [ActionOnObject], label: "piercing, poking holes"}
  Typing: {parents: [ActionOnObject], label: "typing on a keyboard"}
  Writing: {parents: [PurposefulAction], label: "writing"}
  LyingDown: [VoluntaryBodyMovement]
  Sleeping: {parents: [PurposefulAction], label: "sleeping, going to bed"}
  Listening: [Perceiving-Voluntary]
  Climbing: [VoluntaryBodyMovement]
  Unfolding: [ActionOnObject]
  ThrowingAnObject: {parents: [TransportationEvent], label: "throwing, tossing"}
  Feeding: {parents: [ActionOnObject], label: "feeding a person or a pet"}
  Cooler: {parents: [ContainerArtifact, CoolingDevice], label: "cooler, ice chest (no refrigerator)"}
  # --- widening for development how-tos and VirtualHome text ------------------------------------
  Grate: {parents: [Rack-Holder], label: "grate: a frame of bars (of a grill, a fireplace)"}
  Cloche: {parents: [ContainerLid], label: "cloche, bell jar: a glass cover over plants or food"}
  Seed-PlantPart: {parents: [PlantPart], label: "seed"}
  Coaster: {parents: [TableCovering], label: "coaster under a glass or cup"}
  Stopper-Plug: {parents: [ContainerLid], label: "plug, stopper (of a sink, a bath, a bottle)"}
  String-Cord: {parents: [HouseholdObject], label: "string, twine, cord"}
  Lighter: {parents: [PhysicalDevice], label: "lighter"}
  TelevisionChannel: {parents: [DeviceState], label: "television channel"}
  RetailStore: {parents: [Place-NonAgent], label: "shop, store: grocery store, supermarket, butcher's"}
  Playing: {parents: [PurposefulAction], label: "playing: a game, with a child or a pet, music"}
  # --- round 2 of widening: household vocabulary area by area ----------------------------------
  MediaContent: {parents: [InformationBearingThing], label: "music, a film, a show, an email, a web page: what a device plays or shows"}
  Instructions-Text: {parents: [InformationBearingThing], label: "instructions, directions, a recipe"}
  Texture-Tactile: {parents: [Quantity], label: "texture, consistency"}
  RangeHood: {parents: [ElectricalHouseholdAppliance], label: "range hood, exhaust hood over a stove"}
  Paint: {parents: [LiquidTangibleThing], label: "paint"}
  PetAccessory: {parents: [HouseholdObject], label: "pet supplies: collar, leash, cat litter"}
  Repairing: {parents: [ActionOnObject], label: "repairing, mending, patching"}
  ShapingSomething: {parents: [ActionOnObject], label: "shaping, forming (dough, patties, rice balls)"}
  Grooming: {parents: [ActionOnObject], label: "grooming: combing, brushing hair or a pet's coat"}
  PassingSomethingOver: {parents: [Moving], label: "running something over or through (a vacuum over a rug, a comb through hair)"}
  # (no household concept, so the islands and continents WordNet files under "land" keep none)
  Ground-Outdoors: {parents: [Place-NonAgent], label: "the ground, the solid surface outdoors"}
  # --- round 3 of widening: materials, creases, layers, pests ---------------------------------
  Material-Household: {parents: [HouseholdObject], label: "material a household thing is made of: plastic, metal, glass, wood"}
  Plastic-Material: {parents: [Material-Household], label: "plastic"}
  Metal-Material: {parents: [Material-Household], label: "metal: steel, stainless steel, aluminium, copper, cast iron"}
  Glass-Material: {parents: [Material-Household], label: "glass (the material)"}
  Wood-Material: {parents: [Material-Household], label: "wood, hardwood, bamboo"}
  Stone-Material: {parents: [Material-Household], label: "stone: granite, marble"}
  Ceramic-Material: {parents: [Material-Household], label: "ceramic, porcelain"}
  Rubber-Material: {parents: [Material-Household], label: "rubber, latex"}
  Leather-Material: {parents: [Material-Household], label: "leather, suede, chamois"}
  Fiber-Material: {parents: [Material-Household], label: "textile fibre: cotton, wool, nylon, polyester"}
  Wrinkle: {parents: [SurfaceRegion-Tangible], label: "wrinkle, crease, fold in fabric or paper"}
  LayerOfSubstance: {parents: [Portion], label: "layer, coat, film of a substance (a layer of gravel, a coat of polish)"}
  Pest: {parents: [HouseholdObject], label: "insect, spider, snail or rodent in a home or garden: ants, flies, aphids, slugs, rats"}
  # --- round 4 of widening (dev9/dev10): light, fixtures, frames, gifts, tubes -------------------
  Sunlight: {parents: [HouseholdQuantity], label: "sunlight, direct sun, daylight (kept in or out of it, like heat)"}
  Shade-Light: {parents: [HouseholdQuantity], label: "shade: where direct sunlight does not fall (kept in it, moved into it)"}
  Fixture-Household: {parents: [HouseholdObject], label: "fixture: a thing fixed in place in a home (a tap, a shower head, a light fitting)"}
  PictureFrame: {parents: [HouseholdObject], label: "frame of a picture or a mirror"}
  Gift-Present: {parents: [HouseholdObject], label: "gift, present"}
  Tube-Conduit: {parents: [HouseholdObject], label: "tube, tubing: a long hollow conduit (a siphon tube, the tube of a vacuum cleaner)"}
  # --- round 5 of widening (dev11): shapes, simmering -------------------------------------------
  ShapedPiece: {parents: [Portion], label: "a piece of something given a shape: a square of cloth or dough, a roll of clothes"}
  SimmeringPoint: {parents: [Temperature], label: "simmer: a temperature just below the boil"}
  # --- round 6 (session 26): outdoor things, first aid, coatings, money --------------------------
  Seashell: {parents: [SolidTangibleThing, HouseholdObject], label: "a seashell, a shell gathered on a beach"}
  Invertebrate-Animal: {parents: [EmbodiedAgent, HouseholdAgent], label: "a worm, a larva: a small soft-bodied animal of a garden, a hive or a bait box"}
  BodyOfWater: {parents: [Place-NonAgent, HouseholdRegion], label: "a pond, a lake, a river, the sea"}
  Coating-Substance: {parents: [LiquidTangibleThing], label: "a protective coating sprayed or wiped on: water repellent, silicone spray"}
  Money: {parents: [PortableObject, HouseholdObject], label: "cash: notes and coins"}
  WeatherCondition: {parents: [HouseholdQuantity], label: "the weather a thing is kept out of or dried in: rain, wind"}
  Humidity: {parents: [MeasurableQuantity, HouseholdQuantity], label: "humidity: the wetness of the air, kept within a range"}
  Tangle: {parents: [SolidTangibleThing, HouseholdObject], label: "a tangle: a knotted mass of hair, thread or line"}
  Wound: {parents: [PhysicalPartOfObject], label: "a cut, a graze, a burn, a bruise, a sting: damage to skin or bark"}

extra_parents:
  HeatingDevice: [HeatSource]
  LightFixture: [Fixture-Household]
  Kettle: [HotBeveragePot]
  CowsMilk-Product: [Milk]
  Cup: [Tableware]
  DinnerPlate: [Tableware]
  Saucer: [Tableware]
  Bowl-Eating: [Tableware]
  DrinkingGlass: [Tableware]
  SilverwarePiece: [Tableware]

household_roots:
  HouseholdObject: [FurniturePiece, FoodOrDrinkOrIngredient, Container, PhysicalDevice,
                    PersonalProduct, StationeryProduct, TextileArtifact, CommunicationDevice,
                    HolderGripper, Tablet-Pellet, Garbage, Content, Vapor, IceCube, Ice,
                    Water, GaseousTangibleThing, LiquidTangibleThing, Granular, PlumbingFixture,
                    HardCopyInformationBearingObject, PortalCovering, Bathtub, Plant,
                    AnimalBodyPart, MechanicalDevice, MediaContent]
  HouseholdAgent: [Person, DomesticPet]
  HouseholdRegion: [SurfaceRegion-Tangible, Cavity, Line-Mark, Portion, PhysicalPartOfObject,
                    RoomInAConstruction, Place-Setting, Seat-Place, Location-Household,
                    DiningArea, Surface-Household, Direction, WallOfAConstruction,
                    Building, LevelOfAConstruction, Stairway]
  HouseholdQuantity: [Amount-Quantity, Size, Temperature, HeatLevel, Heat, Flame, Dirtiness,
                      Taste-Preference, DeviceState, ContainerState, Texture-Tactile]
  HouseholdAction: [PurposefulAction, IntrinsicStateChangeEvent, TemperatureChangingProcess,
                    PhysicalTransformationEvent]

# roles: how the formal instruction fills each role.  slots: object (direct objects),
# goal (a spatial post-condition, purposeOf-Generic), source (fromLocation), instrument
# (deviceUsed, "with ..."), amount, duration, condition ("until ...").  range: the slot's value
# must be an instance of one of these classes (unset: anything counts).
roles:
  objectActedOn: {ns: knowrob, slots: [object], label: "the object acted on"}
  purposeOf-Generic: {slots: [goal], label: "the goal: a spatial relation that shall hold afterwards"}
  fromLocation: {ns: knowrob, slots: [source], label: "where the object comes from"}
  toLocation: {ns: knowrob, slots: [goal], label: "where the object goes"}
  deviceUsed: {ns: knowrob, slots: [instrument], label: "the tool or device used"}
  perceivedThings: {ns: knowrob, slots: [object, goal], label: "what is looked at"}
  duration: {slots: [duration, condition], label: "how long (or until when)"}
  amountOfSubstance: {slots: [amount], label: "how much"}
  containerFilled: {slots: [object, goal], range: [Container, FoodVessel, PhysicalDevice],
                    label: "the container being filled"}
  substanceFilledIn: {slots: [object, instrument, amount],
                      range: [FoodOrDrinkOrIngredient, FluidTangibleThing, Water],
                      label: "what the container is filled with"}
  deviceSetting: {slots: [goal], label: "the setting a device is turned to"}

# actions: required and optional roles.  A class without its own entry takes the entry of its
# nearest superclass that has one (so PuttingIntoARefrigerator behaves like
# PuttingSomethingSomewhere).
actions:
  PurposefulAction: {required: [], optional: [objectActedOn, deviceUsed, duration]}
  ActionOnObject: {required: [objectActedOn], optional: [deviceUsed, duration]}
  PuttingSomethingSomewhere: {required: [objectActedOn, purposeOf-Generic], optional: [fromLocation, deviceUsed]}
  TakingSomething: {required: [objectActedOn], optional: [fromLocation, purposeOf-Generic]}
  PickingUpAnObject: {required: [objectActedOn], optional: [fromLocation, deviceUsed]}
  LiftingAnObject: {required: [objectActedOn], optional: [fromLocation]}
  PuttingDownAnObject: {required: [objectActedOn], optional: [purposeOf-Generic]}
  TransportationEvent: {required: [objectActedOn, purposeOf-Generic], optional: [fromLocation]}
  Moving: {required: [objectActedOn], optional: [purposeOf-Generic, fromLocation]}
  PushingAnObject: {required: [objectActedOn], optional: [purposeOf-Generic]}
  PullingAnObject: {required: [objectActedOn], optional: [fromLocation, purposeOf-Generic]}
  ServingFoodOrDrink: {required: [objectActedOn], optional: [purposeOf-Generic, toLocation, deviceUsed]}
  RemovingSomething: {required: [objectActedOn], optional: [fromLocation, purposeOf-Generic, deviceUsed]}
  FluidFlow-Translation: {required: [objectActedOn], optional: [purposeOf-Generic, fromLocation, amountOfSubstance]}
  PouringSomethingInto: {required: [objectActedOn, purposeOf-Generic], optional: [fromLocation, amountOfSubstance]}
  PouringSomethingOnto: {required: [objectActedOn, purposeOf-Generic], optional: [fromLocation, amountOfSubstance]}
  FillingProcess: {required: [containerFilled, substanceFilledIn], optional: [fromLocation, amountOfSubstance]}
  Incorporation-Physical: {required: [objectActedOn], optional: [purposeOf-Generic, amountOfSubstance, deviceUsed]}
  Mixing: {required: [objectActedOn], optional: [deviceUsed, purposeOf-Generic, duration]}
  Stirring: {required: [objectActedOn], optional: [deviceUsed, duration]}
  Shaking: {required: [objectActedOn], optional: [duration, purposeOf-Generic]}
  Waiting: {required: [duration], optional: []}
  ControllingAPhysicalDevice: {required: [objectActedOn], optional: [deviceSetting]}
  TurningOnPoweredDevice: {required: [objectActedOn], optional: [deviceSetting]}
  TurningOffPoweredDevice: {required: [objectActedOn], optional: []}
  OpeningSomething: {required: [objectActedOn], optional: [deviceUsed]}
  ClosingSomething: {required: [objectActedOn], optional: [deviceUsed]}
  CoveringSomething: {required: [objectActedOn], optional: [deviceUsed]}
  CuttingSomething: {required: [objectActedOn], optional: [deviceUsed, purposeOf-Generic]}
  PreparingFoodOrDrink: {required: [objectActedOn], optional: [deviceUsed, duration, purposeOf-Generic]}
  CookingFood: {required: [objectActedOn], optional: [duration, deviceUsed, purposeOf-Generic]}
  HeatingProcess: {required: [objectActedOn], optional: [duration, deviceUsed, purposeOf-Generic]}
  Boiling: {required: [objectActedOn], optional: [duration, purposeOf-Generic]}
  Steeping: {required: [objectActedOn], optional: [duration, purposeOf-Generic]}
  SpreadingOntoSurface: {required: [objectActedOn], optional: [deviceUsed, purposeOf-Generic]}
  Cleaning: {required: [objectActedOn], optional: [deviceUsed]}
  WashingDishes: {required: [objectActedOn], optional: [deviceUsed]}
  SelectingSomething: {required: [objectActedOn], optional: []}
  UsingAnObject: {required: [objectActedOn], optional: [purposeOf-Generic]}
  FollowingInstructions: {required: [objectActedOn], optional: []}
  CheckingWhetherConditionObtains: {required: [], optional: [objectActedOn, perceivedThings]}
  Perceiving: {required: [perceivedThings], optional: [duration]}
  VisualPerception: {required: [perceivedThings], optional: [duration]}
  Tasting: {required: [objectActedOn], optional: []}
  LeavingAsIs: {required: [], optional: [objectActedOn]}
  CausingToBeInACertainCondition: {required: [objectActedOn, purposeOf-Generic], optional: []}
  IntrinsicStateChangeEvent: {required: [objectActedOn], optional: [purposeOf-Generic]}
  MaintainingCondition: {required: [objectActedOn], optional: [purposeOf-Generic, duration]}
  ArrangingObjects: {required: [objectActedOn], optional: []}
  Measuring: {required: [objectActedOn], optional: [deviceUsed, amountOfSubstance]}
  Remembering: {required: [], optional: [objectActedOn]}
  Attempting: {required: [], optional: [objectActedOn]}
  Repeating: {required: [], optional: [objectActedOn]}
  Continuing: {required: [], optional: [objectActedOn, duration]}
  Stopping: {required: [], optional: [objectActedOn]}
  VoluntaryBodyMovement: {required: [], optional: [purposeOf-Generic]}
  Finding: {required: [objectActedOn], optional: [fromLocation]}
  LookingForSomething: {required: [objectActedOn], optional: [fromLocation]}

# spatial relations (object properties) cogito adds; the KnowRob ones are copied as they are.
relations:
  on-UnderspecifiedSurface: {parent: on-Physical, label: "on (a surface), Cyc's on-UnderspecifiedSurface"}
  in-UnderspecifiedContainer: {parent: in-ContGeneric, label: "in (a container), Cyc's in-UnderspecifiedContainer"}
  nextTo: {parent: near, label: "next to: near and beside"}
  at-UnderspecifiedLocation: {parent: spatiallyRelated, label: "at"}
  to-UnderspecifiedLocation: {parent: spatiallyRelated, label: "to, towards"}
  around-Generally: {parent: near, label: "around"}
  between-Generally: {parent: spatiallyRelated, label: "between"}
  across-Generally: {parent: aboveOf, label: "across, over the width of"}
  upTo-Level: {parent: spatiallyRelated, label: "up to (a fill level)"}
  covers-Generic: {parent: on-Physical, label: "covering"}

# prepositions (as in the gold format, multiword with '_'):
#   relation: the ontology relation or role; kind: goal (a spatial post-condition), source
#   (fromLocation), instrument (deviceUsed), destination, level, time (no spatial relation).
prepositions:
  "on": {relation: on-UnderspecifiedSurface, kind: goal}
  onto: {relation: on-UnderspecifiedSurface, kind: goal}
  on_top_of: {relation: on-UnderspecifiedSurface, kind: goal}
  upon: {relation: on-UnderspecifiedSurface, kind: goal}
  atop: {relation: on-UnderspecifiedSurface, kind: goal}
  in: {relation: in-UnderspecifiedContainer, kind: goal}
  into: {relation: in-UnderspecifiedContainer, kind: goal}
  inside: {relation: in-UnderspecifiedContainer, kind: goal}
  inside_of: {relation: in-UnderspecifiedContainer, kind: goal}
  within: {relation: in-UnderspecifiedContainer, kind: goal}
  in_front_of: {relation: inFrontOf-Generally, kind: goal}
  before: {relation: inFrontOf-Generally, kind: goal}
  behind: {relation: behind-Generally, kind: goal}
  in_back_of: {relation: behind-Generally, kind: goal}
  to_the_left_of: {relation: toTheLeftOf, kind: goal}
  left_of: {relation: toTheLeftOf, kind: goal}
  on_the_left_of: {relation: toTheLeftOf, kind: goal}
  on_the_left_side_of: {relation: toTheLeftOf, kind: goal}
  to_the_left_side_of: {relation: toTheLeftOf, kind: goal}
  to_the_right_of: {relation: toTheRightOf, kind: goal}
  right_of: {relation: toTheRightOf, kind: goal}
  on_the_right_of: {relation: toTheRightOf, kind: goal}
  on_the_right_side_of: {relation: toTheRightOf, kind: goal}
  to_the_right_side_of: {relation: toTheRightOf, kind: goal}
  to_the_side_of: {relation: toTheSideOf, kind: goal}
  on_the_side_of: {relation: toTheSideOf, kind: goal}
  beside: {relation: nextTo, kind: goal}
  next_to: {relation: nextTo, kind: goal}
  alongside: {relation: nextTo, kind: goal}
  by: {relation: near, kind: goal}
  near: {relation: near, kind: goal}
  close_to: {relation: near, kind: goal}
  near_to: {relation: near, kind: goal}
  around: {relation: around-Generally, kind: goal}
  in_the_center_of: {relation: inCenterOf, kind: goal}
  in_the_centre_of: {relation: inCenterOf, kind: goal}
  in_the_middle_of: {relation: inCenterOf, kind: goal}
  at_the_center_of: {relation: inCenterOf, kind: goal}
  above: {relation: aboveOf, kind: goal}
  over: {relation: aboveOf, kind: goal}
  under: {relation: belowOf, kind: goal}
  below: {relation: belowOf, kind: goal}
  beneath: {relation: belowOf, kind: goal}
  underneath: {relation: belowOf, kind: goal}
  between: {relation: between-Generally, kind: goal}
  across: {relation: across-Generally, kind: goal}
  at: {relation: at-UnderspecifiedLocation, kind: goal}
  to: {relation: to-UnderspecifiedLocation, kind: destination}
  toward: {relation: to-UnderspecifiedLocation, kind: destination}
  towards: {relation: to-UnderspecifiedLocation, kind: destination}
  up_to: {relation: upTo-Level, kind: level}
  from: {relation: fromLocation, kind: source}
  out_of: {relation: fromLocation, kind: source}
  "off": {relation: fromLocation, kind: source}
  off_of: {relation: fromLocation, kind: source}
  away_from: {relation: fromLocation, kind: source}
  with: {relation: deviceUsed, kind: instrument}
  using: {relation: deviceUsed, kind: instrument}
  for: {relation: null, kind: time}
  during: {relation: null, kind: time}
  until: {relation: null, kind: time}
  of: {relation: null, kind: part}

# refinements: an action concept read from the verb becomes a more specific one when its object
# or goal landmark is an instance of one of the listed classes ("put the dishes into the
# dishwasher" is LoadingADishwasher, preheating an oven PreheatOven).  The first matching rule
# wins.  exact: the rule refines only its sources themselves, not their subclasses (a verb that
# names a narrower action keeps it).
refinements:
  - {from: [ArrangingObjects], to: SettingATable, object_is_a: [Table-PieceOfFurniture], exact: true}
  # (dishes, cutlery, pots go into a dishwasher; putting the detergent in is no loading)
  - {from: [PuttingSomethingSomewhere], to: LoadingADishwasher, goal_is_a: [Dishwasher, RackOfDishwasher],
     object_is_a: [Tableware, EatingVessel, SilverwarePiece, CookingVessel, Container, CookingUtensil, FoodUtensil]}
  - {from: [PuttingSomethingSomewhere], to: LoadingADishwasher, object_is_a: [Dishwasher]}
  # (storing in the fridge stays Storing: only a plain putting is refined)
  - {from: [PuttingSomethingSomewhere, Moving], exact: true, to: PuttingIntoARefrigerator, goal_is_a: [Refrigerator, Freezer, Refrigerator-Freezer]}
  # (a screw or a bulb screwed in is attached, one screwed out removed; a lid closes or opens its jar)
  - {from: [ClosingSomething], exact: true, to: AttachingSomething, object_is_a: [Fastener, Lightbulb]}
  - {from: [OpeningSomething], exact: true, to: RemovingSomething, object_is_a: [Fastener, Lightbulb]}
  # ("screw the lid back on the jar" closes it: a lid screwed on)
  - {from: [AttachingSomething], exact: true, to: ClosingSomething, object_is_a: [ContainerLid]}
  - {from: [TurningOnPoweredDevice], to: TurningOnHeatingDevice, object_is_a: [HeatSource, Kettle, CookingRange, Oven]}
  # (setting a grill or a burner alight turns it on; a candle, tinder or brandy lit is set burning)
  - {from: [CausingToBeInACertainCondition], exact: true, to: TurningOnHeatingDevice, object_is_a: [HeatingDevice, CookingRange]}
  - {from: [TurningOffPoweredDevice], to: TurningOffHeatingDevice, object_is_a: [HeatSource, Kettle, CookingRange, Oven]}
  - {from: [TurningOnPoweredDevice], to: TurningOnWater, object_is_a: [Tap-FlowControlDevice, Water]}
  - {from: [TurningOffPoweredDevice], to: TurningOffWater, object_is_a: [Tap-FlowControlDevice, Water]}
  # (a tap opened lets the water run; one closed stops it)
  - {from: [OpeningSomething], exact: true, to: TurningOnWater, object_is_a: [Tap-FlowControlDevice]}
  - {from: [ClosingSomething], exact: true, to: TurningOffWater, object_is_a: [Tap-FlowControlDevice]}
  # ("turn the burner to high" switches it on; "turn the heat down to low" only sets the heat: no device)
  - {from: [ControllingAPhysicalDevice], to: TurningOnHeatingDevice, object_is_a: [HeatingElement, HeatingDevice, CookingRange, Oven, Kettle], goal_is_a: [HeatLevel]}
  - {from: [IntrinsicStateChangeEvent, CausingToBeInACertainCondition, HeatingProcess], to: Boiling, goal_is_a: [BoilingPoint]}
  - {from: [IntrinsicStateChangeEvent, CausingToBeInACertainCondition, HeatingProcess], to: SimmeringFood, goal_is_a: [SimmeringPoint]}
  - {from: [MaintainingCondition, LeavingAsIs], to: Steeping, goal_is_a: [LiquidTangibleThing, Water], object_is_a: [TeaBag, TeaLeaves, FoodOrDrinkOrIngredient]}
  - {from: [CookingFood], to: BoilingFood, object_is_a: [Noodle, Rice]}
  # (boiling a food, not a liquid, cooks it: "boil the eggs for 8 minutes"; "boil the syrup" stays Boiling)
  - {from: [Boiling], exact: true, to: BoilingFood, object_is_a: [Noodle, Rice, Egg-Foodstuff, Potato, Vegetable-Food, Beans-Food, Carrot]}
  - {from: [CookingFood], to: BoilingFood, goal_is_a: [Water]}
  # (poured on, onto or over something; what is poured into something stays PouringSomethingInto,
  # be it a pan, a sink or a cup of coffee)
  - {from: [PouringSomethingInto], to: PouringSomethingOnto, goal_prepositions: ["on", "onto", "over", "upon", "on_top_of", "across", "around"]}
  # covering something in a substance ("cover the sponge in soap") is applying the substance
  - {from: [CoveringSomething], exact: true, to: ApplyingStuffToSurface, goal_is_a: [CleaningSubstance, ToiletrySubstance, Polish-Substance, Paint, Food, FoodIngredientOnly]}
  # (covering a pot or a grill closes it -- with its lid, if anything; with foil or a towel it is covered;
  # wrapping a dish or a box in film or paper is no closing, so the rule is exact)
  - {from: [CoveringSomething], exact: true, to: ClosingSomething, object_is_a: [Container, Grill-Cooking], instrument_is_a: [ContainerLid, PortalCovering]}
  # pushing or pressing a button ("push down the button") is pressing a button
  - {from: [PushingAnObject, Pressing], to: PressingAButton, object_is_a: [Button-ControlDevice]}
  # running a vacuum cleaner over the floor is vacuuming
  - {from: [PassingSomethingOver], exact: true, to: Vacuuming, object_is_a: [VacuumCleaner]}
  # a hand run over the dog's coat touches it; a knife run around the cake tin, a string run round
  # the frame is put along a way (as annotators have "run" in this sense, never a mere passing over)
  - {from: [PassingSomethingOver], exact: true, to: TouchingSomething, object_is_a: [AnimalBodyPart]}
  - {from: [PassingSomethingOver], exact: true, to: PuttingSomethingSomewhere, object_is_a: [HandTool, String-Cord, PowerCord]}
  # cutting or slicing something off or from something is cutting off a piece ("cut the florets off the stalk")
  - {from: [CuttingSomething, CuttingInPieces], exact: true, to: CuttingOffAPiece, prepositions: ["off", "off_of", "from"]}
  - {from: [CuttingSomething], to: CuttingInPieces, goal_is_a: [Portion, Bread-Slice]}
  # cutting a living plant (grass, a bush) is pruning it; cutting food is not
  - {from: [CuttingSomething], exact: true, to: Pruning, object_is_a: [Plant]}
  # knocking or tapping something off something is taking it away ("knock the ice off the scraper")
  - {from: [TouchingSomething], exact: true, to: RemovingSomething, prepositions: ["off", "off_of", "from"]}
  # pulling something out of or off something is taking it away from there
  - {from: [PullingAnObject], exact: true, to: RemovingSomething, prepositions: ["out_of", "off", "off_of", "from"]}
  # pushing something into something is putting it there ("push the stick into the mold"); so is
  # tipping it into or onto something ("tip the sprouts into a bowl": 13 of 16 times in the dev golds)
  - {from: [PushingAnObject], exact: true, to: PuttingSomethingSomewhere, goal_prepositions: ["into"]}
  - {from: [TiltingAnObject], exact: true, to: PuttingSomethingSomewhere, goal_prepositions: ["into", "onto"]}
  # handing someone food or drink is feeding them ("give your dog a treat")
  - {from: [HandingOver], exact: true, to: Feeding, object_is_a: [FoodOrDrinkOrIngredient]}
  # taking the pit or core out of a fruit is pitting or coring it
  - {from: [RemovingSomething, TakingSomething], exact: true, to: RemovingCoreOrPit, object_is_a: [PitOrCore-FoodPart]}
  # (tableware is dried as dishes; a pan or a pot is just dried)
  - {from: [Drying], to: DryingDishes, object_is_a: [Tableware, EatingVessel, SilverwarePiece]}
  - {from: [Cleaning, Washing], exact: true, to: WashingDishes, object_is_a: [Tableware, EatingVessel, SilverwarePiece, CookingVessel]}
  # a verb of cooling, freezing, melting or heating whose object is a food names the food-preparing action
  # (seeds cooled after toasting are food too)
  # (and so is a piece of it: "melt the cubes"; a portion warmed is a helping, but wax flakes melt as wax)
  - {from: [CoolingProcess], exact: true, to: CoolingFood, object_is_a: [FoodOrDrinkOrIngredient, Seed-PlantPart, PieceOfFood]}
  - {from: [Freezing], exact: true, to: FreezingFood, object_is_a: [FoodOrDrinkOrIngredient, PieceOfFood]}
  - {from: [Melting], exact: true, to: MeltingFood, object_is_a: [FoodOrDrinkOrIngredient, PieceOfFood]}
  - {from: [HeatingProcess], exact: true, to: HeatingFood, object_is_a: [FoodOrDrinkOrIngredient, PieceOfFood, Portion]}
  # heating an oven or a grill (no food) is getting it hot for what is cooked on it
  - {from: [HeatingFood, HeatingProcess], exact: true, to: PreheatOven, object_is_a: [Oven]}
  - {from: [HeatingFood, HeatingProcess], exact: true, to: Preheating, object_is_a: [HeatingDevice]}
  - {from: [Preheating], exact: true, to: PreheatOven, object_is_a: [Oven]}
  - {from: [ThrowingAnObject], to: ThrowingSomethingAway, goal_is_a: [TrashContainer, WasteBasket, Garbage]}
  # (laundry dried in a dryer or on a clothesline; shoes, a sweater or a hat left to dry, dried flat
  # or in the shade are dried: the golds give DryingLaundry 1 time in 12 without such a place)
  - {from: [Drying], exact: true, to: DryingLaundry, object_is_a: [Clothing, BedLinen, ClothTowel], goal_is_a: [ClothesDryer, Clothesline]}
  - {from: [Cleaning, Scrubbing, Washing, ApplyingStuffToSurface, RemovingSomething], exact: true, to: TeethCleaning, object_is_a: [Tooth]}
  # ("keep the jam in the fridge", "keep the bulbs in a paper bag": stored there; not "keep the cutlets
  # warm in the oven", an oven being a box, nor "keep the cat in another room")
  - {from: [MaintainingCondition], exact: true, to: Storing, goal_prepositions: [in, inside],
     goal_is_a: [Refrigerator, Freezer, Refrigerator-Freezer, Jar, Drawer, Cupboard, Bag, Bowl-Generic]}

# preferences: what the objects / goal landmarks of an action usually are -- soft evidence for the
# word-sense disambiguator ("bring the cup to the table" is carrying, "bring the water to a boil"
# causing a state; "drink the coffee" is the beverage).  A class without an entry takes the entry
# of its nearest superclass that has one; an empty entry ({}) stops the inheritance.
preferences:
  CausingToBeInACertainCondition: {goal: [HouseholdQuantity]}
  IntrinsicStateChangeEvent: {goal: [HouseholdQuantity]}
  ChangingDeviceState: {}
  TemperatureChangingProcess: {}
  StateOfMatterChangeEvent: {}
  Dissolving: {}
  OpeningSomething: {}
  ClosingSomething: {}
  TransportationEvent: {object: [HouseholdObject, HouseholdAgent],
                        goal: &transport_goals [HouseholdObject, HouseholdRegion, HouseholdAgent, HeatLevel, Heat]}
  # ("apply a second coat": a layer of stuff is what is applied; its goals are a transport's)
  ApplyingStuffToSurface: {object: [HouseholdObject, HouseholdAgent, LayerOfSubstance], goal: *transport_goals}
  Translation-LocationChange: {goal: [HouseholdRegion, HouseholdObject, HouseholdAgent]}
  DrinkingEvent: {object: [Drink, LiquidTangibleThing, FluidTangibleThing]}
  EatingEvent: {object: [FoodOrDrinkOrIngredient, Meal]}
  FluidFlow-Translation: {object: [FluidTangibleThing, FoodOrDrinkOrIngredient, Granular, Content, Portion]}
  FillingProcess: {}
  Spraying: {}
  Watering: {object: [Plant, PlantPart, Soil, Garden, Flowerpot]}
  Fertilizing: {object: [Plant, PlantPart, Soil, Garden, Flowerpot]}
  Feeding: {object: [HouseholdAgent, Plant]}
  Folding: {object: [TextileArtifact, TableCovering, HardCopyInformationBearingObject, WrappingMaterial,
                     Napkin, PaperTowel, FoodOrDrinkOrIngredient, FurniturePiece, Bag, PackagingContainerProduct]}
  Mixing: {object: [FoodOrDrinkOrIngredient, FluidTangibleThing, Granular, Content, Portion, CleaningSubstance]}
  Repotting: {object: [Plant, PlantPart, Flowerpot, Soil]}
  Planting: {object: [Plant, PlantPart, Flowerpot, Soil, Garden]}
  ControllingAPhysicalDevice: {object: [PhysicalDevice, MechanicalDevice, HeatSource, Heat, HeatLevel,
                                        DeviceState, Water, LightFixture]}
  PreparingFoodOrDrink: {object: [FoodOrDrinkOrIngredient, Content, Portion, Dough]}
  # "spread butter over the corn" spreads stuff; "spread the tablecloth" unfolds a sheet
  SpreadingOntoSurface: {object: [FoodOrDrinkOrIngredient, FluidTangibleThing, Granular, CleaningSubstance, Fertilizer,
                                  Soil, Content, Portion]}
  Unfolding: {object: [TextileArtifact, TableCovering, HardCopyInformationBearingObject, WrappingMaterial,
                       Napkin, PaperTowel, Bag, PackagingContainerProduct]}
  VoluntaryBodyMovement: {goal: [HouseholdObject, HouseholdRegion]}

# context_words: words a how-to uses around the concept's things (what they hold, what is done
# with them, where they are) -- part of a noun sense's signature, so the instruction's and the
# how-to's other words choose between senses with different concepts (a pot with soil and a plant
# is a flowerpot, one on the stove a cooking pot).  Inherited by nothing: each concept its own.
context_words:
  Flowerpot: "plant houseplant soil potting water watering root repot seedling garden flower windowsill drainage saucer grow"
  Soil: "plant houseplant pot potting root seed seedling garden dig water watering compost fertilizer grow"
  Plant: "pot soil water watering leaf leaves root grow sun windowsill garden fertilizer prune"
  Flower-PlantPart: "stem petal vase bloom pick plant"
  CounterTop: "kitchen wipe clean spray surface sink crumbs cutting board chop sponge cloth spill"
  Sideboard: "dining room china cabinet drawers shelves sideboard"
  StoveTopCookingPot: "stove burner boil boiling simmer cook pasta soup stew water heat lid stir drain noodles"
  HotBeveragePot: "tea coffee brew steep kettle pour cup mug hot serve"
  Toilet: "bathroom flush seat toilet_paper lid bowl brush restroom"
  Stool-Seat: "sit chair counter bar seat"
  Can-Container: "open opener lid tin soup beans drink soda recycle label"
  Dirtiness: "clean wipe wash scrub stain mess spill dust sponge cloth dirty remove rinse"
  GardenTool: "garden water tap spray nozzle coil reel drain lawn plant outdoor soil dig hose"
  Fastener: "screw nut bolt washer tighten loosen screwdriver wrench spanner thread hinge fasten unscrew"
  CoffeeBeans: "ground grind grinder scoop measure tablespoon spoonful filter press carafe beans grounds coarse fine bag"
  Coffee-Beverage: "drink sip mug cup pour brew brewed hot serve milk sugar cream steep stir"
  Tea-Beverage: "drink sip cup mug pour hot serve milk sugar honey lemon steep stir"
  TeaLeaves: "loose leaves infuser strainer steep teaspoon measure bag teapot"
  Bowl-Generic: "mix mixing whisk beat crack combine stir batter dough egg flour sugar ingredients knead"
  Bowl-Eating: "eat serve cereal soup oatmeal breakfast spoon dinner table milk dish wash"
  HotChocolate: "drink mug cup milk hot pour sip"
  Cocoa-ThePowder: "powder tablespoon teaspoon measure sift flour bake cake unsweetened"
  Chocolate: "bar chip melt chop piece eat candy dark milk"
  BreakfastCereal: "bowl milk breakfast spoon box pour eat"
  CerealFood: "grain flour wheat oat harvest cook"
  Garlic: "clove peel mince crush chop onion press"
  Spice: "ground pinch teaspoon season sprinkle jar spice"
  Pepper-Ground: "salt season sprinkle pinch grind shaker ground black"
  Pepper-Vegetable: "chop slice dice seed stem red green bell vegetable onion"
  EatingVessel: "plate wash dry rinse cupboard table serve stack dishwasher"
  Food-ReadyToEat: "recipe serve cook prepare meal dinner taste"
  Floor-Room: "sweep mop vacuum clean tile carpet kitchen room"
  LevelOfAConstruction: "stairs upstairs downstairs building elevator"
  Food: "eat leftover leftovers scrape plate throw fridge wrap cook solid"
  FoodOrDrinkOrIngredient: "ingredient nutrient"
  Ice: "cube tray freezer glass drink cold"
  Topping-Food: "cake frosting spread icing decorate cupcake"
  Line-Mark: "mark fill draw measure level"
  PowerCord: "plug outlet electric cable unplug charge"
  CowsMilk-Product: "pour glass carton fridge cereal coffee tea drink"
  Herb-Food: "leaves chop fresh garnish tea sprig"
  Candy: "eat sweet chew wrapper"
  Notebook: "write pen pencil page paper"
  Computer: "laptop keyboard mouse screen type internet email turn_on"
  Paper-IBO: "sheet write fold cut towel print"
  Newspaper: "read news page morning"
  PieceOfFood: "cut chop bite small chunk"
  Bread-Slice: "bread toast butter sandwich toaster"
  VideoScreen: "computer television watch display monitor"
  Sieve: "flour sift strain drain pasta"
  TopSide: "surface lid upper"
  ContainerLid: "jar bottle pot close open screw twist"
  Egg-Foodstuff: "crack whisk beat yolk white shell fry boil scramble"
  FoodIngredientOnly: "separate yolk white egg whisk beat"

# physical: real-world extent (x = length, y = width, z = height, metres; a cylinder's x and y are
# its diameter), mass in kg and the collision shape the projection builds.  Classes without an
# entry take the entry of their nearest superclass that has one.
physical:
  # tableware
  DinnerPlate: [0.27, 0.27, 0.025, 0.55, cylinder]
  SoupPlate: [0.24, 0.24, 0.04, 0.5, cylinder]
  DessertPlate: [0.20, 0.20, 0.02, 0.35, cylinder]
  Saucer: [0.15, 0.15, 0.02, 0.15, cylinder]
  Platter: [0.35, 0.25, 0.03, 0.9, box]
  Bowl-Generic: [0.16, 0.16, 0.07, 0.35, cylinder]
  Bowl-Eating: [0.16, 0.16, 0.07, 0.35, cylinder]
  SoupBowl: [0.18, 0.18, 0.07, 0.4, cylinder]
  Bowl-Serving: [0.22, 0.22, 0.09, 0.6, cylinder]
  SaladBowl: [0.26, 0.26, 0.11, 0.8, cylinder]
  SugarBowl: [0.10, 0.10, 0.08, 0.3, cylinder]
  Bowl-Mixing: [0.26, 0.26, 0.12, 0.8, cylinder]
  Cup: [0.08, 0.08, 0.10, 0.25, cylinder]
  Teacup: [0.09, 0.09, 0.07, 0.2, cylinder]
  DrinkingMug: [0.085, 0.085, 0.10, 0.35, cylinder]
  DrinkingGlass: [0.07, 0.07, 0.12, 0.2, cylinder]
  WineGlass: [0.08, 0.08, 0.20, 0.18, cylinder]
  DrinkingBottle: [0.07, 0.07, 0.25, 0.6, cylinder]
  DrinkingCan: [0.066, 0.066, 0.122, 0.37, cylinder]
  Thermos: [0.08, 0.08, 0.28, 0.5, cylinder]
  EatingVessel: [0.22, 0.22, 0.03, 0.45, cylinder]
  Pitcher: [0.12, 0.12, 0.22, 0.6, cylinder]
  Jug: [0.12, 0.10, 0.15, 0.4, cylinder]
  HotBeveragePot: [0.20, 0.15, 0.18, 0.8, cylinder]
  Teapot: [0.20, 0.15, 0.15, 0.8, cylinder]
  CoffeePot: [0.15, 0.12, 0.22, 0.7, cylinder]
  # cutlery
  SilverwarePiece: [0.19, 0.025, 0.015, 0.045, box]
  Fork-SilverwarePiece: [0.19, 0.025, 0.015, 0.045, box]
  DinnerFork: [0.20, 0.025, 0.015, 0.05, box]
  Knife: [0.25, 0.03, 0.02, 0.09, box]
  TableKnife: [0.22, 0.02, 0.01, 0.06, box]
  CarvingKnife: [0.33, 0.04, 0.02, 0.15, box]
  Spoon: [0.18, 0.04, 0.02, 0.04, box]
  Spoon-SilverwarePiece: [0.18, 0.04, 0.02, 0.04, box]
  SoupSpoon: [0.19, 0.045, 0.02, 0.05, box]
  Teaspoon: [0.14, 0.03, 0.015, 0.02, box]
  WoodenSpoon: [0.30, 0.06, 0.02, 0.05, box]
  ServingSpoon: [0.25, 0.06, 0.03, 0.08, box]
  MeasuringSpoon: [0.15, 0.04, 0.02, 0.02, box]
  ChopStick: [0.23, 0.008, 0.008, 0.01, box]
  # table coverings
  PlaceMat: [0.45, 0.30, 0.004, 0.1, box]
  Napkin: [0.20, 0.20, 0.01, 0.02, box]
  PaperTowel: [0.25, 0.25, 0.002, 0.005, box]
  TableCloth: [0.35, 0.25, 0.03, 0.6, box]
  Tray: [0.45, 0.32, 0.03, 0.8, box]
  IceCubeTray: [0.28, 0.11, 0.04, 0.15, box]
  # furniture
  Table-PieceOfFurniture: [1.2, 0.8, 0.75, 30.0, box]
  KitchenTable: [1.2, 0.8, 0.75, 30.0, box]
  EatingTable: [1.4, 0.9, 0.75, 35.0, box]
  DiningRoomTable: [1.8, 0.9, 0.75, 45.0, box]
  CoffeeTable-PieceOfFurniture: [1.0, 0.5, 0.45, 15.0, box]
  Desk-PieceOfFurniture: [1.4, 0.7, 0.75, 35.0, box]
  SideTable: [0.5, 0.5, 0.6, 8.0, box]
  BedsideTable: [0.45, 0.4, 0.55, 10.0, box]
  Chair-PieceOfFurniture: [0.45, 0.45, 0.90, 5.0, box]
  ArmChair: [0.8, 0.8, 0.95, 25.0, box]
  Highchair: [0.55, 0.6, 1.0, 7.0, box]
  Stool-Seat: [0.35, 0.35, 0.65, 3.0, cylinder]
  Bench-Seat: [1.4, 0.35, 0.45, 15.0, box]
  Sofa-PieceOfFurniture: [2.0, 0.9, 0.85, 50.0, box]
  Bed-PieceOfFurniture: [2.0, 1.6, 0.5, 60.0, box]
  CounterTop: [2.0, 0.6, 0.9, 80.0, box]
  Cupboard: [0.8, 0.35, 0.7, 20.0, box]
  Cabinet-PieceOfFurniture: [0.8, 0.6, 0.9, 35.0, box]
  Sideboard: [1.6, 0.45, 0.85, 50.0, box]
  Dresser-PieceOfFurniture: [1.0, 0.5, 0.9, 50.0, box]
  Drawer: [0.5, 0.45, 0.15, 3.0, box]
  Shelf: [0.8, 0.3, 0.02, 3.0, box]
  # appliances
  Refrigerator: [0.6, 0.65, 1.8, 70.0, box]
  Refrigerator-Freezer: [0.7, 0.7, 1.85, 80.0, box]
  Freezer: [0.6, 0.65, 0.85, 40.0, box]
  Dishwasher: [0.6, 0.6, 0.85, 45.0, box]
  RackOfDishwasher: [0.5, 0.5, 0.2, 2.5, box]
  DishRack: [0.45, 0.32, 0.14, 1.0, box]
  Oven: [0.6, 0.6, 0.6, 35.0, box]
  RegularOven: [0.6, 0.6, 0.6, 35.0, box]
  MicrowaveOven: [0.5, 0.4, 0.3, 15.0, box]
  ToasterOven: [0.45, 0.35, 0.25, 6.0, box]
  CookingRange: [0.6, 0.6, 0.9, 50.0, box]
  StoveTop: [0.6, 0.52, 0.05, 10.0, box]
  Burner: [0.2, 0.2, 0.02, 0.8, cylinder]
  Sink: [0.5, 0.45, 0.2, 8.0, box]
  Tap-FlowControlDevice: [0.05, 0.2, 0.3, 1.2, box]
  ElectricalToaster: [0.28, 0.18, 0.19, 1.5, box]
  CoffeeMaker: [0.25, 0.2, 0.35, 2.5, box]
  ElectricMixer: [0.2, 0.1, 0.15, 1.0, box]
  Blender: [0.18, 0.18, 0.40, 3.0, cylinder]
  FoodProcessor: [0.25, 0.2, 0.4, 4.0, box]
  PancakeMaker: [0.35, 0.3, 0.1, 2.0, box]
  ElectricKettle: [0.2, 0.16, 0.24, 1.1, cylinder]
  Grill-Cooking: [0.5, 0.4, 0.2, 6.0, box]
  Clock: [0.3, 0.3, 0.05, 0.6, cylinder]
  Timer-Device: [0.07, 0.07, 0.05, 0.08, cylinder]
  TelevisionSet: [1.1, 0.2, 0.65, 15.0, box]
  ClothesWasher: [0.6, 0.6, 0.85, 70.0, box]
  ClothesDryer: [0.6, 0.6, 0.85, 40.0, box]
  VacuumCleaner: [0.35, 0.3, 1.1, 6.0, box]
  # cookware
  CookingVessel: [0.26, 0.26, 0.06, 1.0, cylinder]
  StoveTopCookingPot: [0.24, 0.24, 0.16, 1.5, cylinder]
  SaucePan: [0.18, 0.18, 0.10, 0.9, cylinder]
  Kettle: [0.2, 0.2, 0.22, 1.0, cylinder]
  OmelettePan: [0.22, 0.22, 0.045, 0.9, cylinder]
  Skillet: [0.28, 0.28, 0.05, 1.2, cylinder]
  Wok: [0.32, 0.32, 0.09, 1.4, cylinder]
  Griddle: [0.45, 0.25, 0.02, 2.0, box]
  CakePan: [0.23, 0.23, 0.05, 0.5, cylinder]
  BakingSheet: [0.43, 0.30, 0.02, 0.6, box]
  Casserole: [0.30, 0.20, 0.08, 1.8, box]
  MeasuringCup: [0.10, 0.10, 0.11, 0.2, cylinder]
  Colander: [0.25, 0.25, 0.12, 0.5, cylinder]
  StrainerForCooking: [0.20, 0.20, 0.08, 0.3, cylinder]
  Sieve: [0.16, 0.16, 0.06, 0.15, cylinder]
  Funnel: [0.12, 0.12, 0.12, 0.06, cylinder]
  ContainerLid: [0.25, 0.25, 0.03, 0.4, cylinder]
  Lid-Pot: [0.25, 0.25, 0.03, 0.4, cylinder]
  # utensils and tools
  Spatula: [0.30, 0.08, 0.02, 0.06, box]
  Tongs: [0.25, 0.04, 0.03, 0.1, box]
  WireWhisk: [0.28, 0.06, 0.06, 0.08, box]
  Ladle: [0.30, 0.09, 0.08, 0.12, box]
  Peeler: [0.17, 0.05, 0.015, 0.04, box]
  Grater: [0.24, 0.10, 0.08, 0.2, box]
  RollingPin: [0.45, 0.06, 0.06, 0.5, cylinder]
  CuttingBoard: [0.40, 0.25, 0.02, 1.0, box]
  CanOpener: [0.20, 0.05, 0.03, 0.15, box]
  BottleOpener: [0.12, 0.04, 0.01, 0.04, box]
  Corkscrew: [0.12, 0.08, 0.02, 0.08, box]
  Scissors: [0.20, 0.08, 0.01, 0.08, box]
  OvenMitt: [0.30, 0.17, 0.03, 0.1, box]
  Apron: [0.35, 0.25, 0.02, 0.25, box]
  ClothTowel: [0.25, 0.20, 0.02, 0.08, box]
  DishTowel: [0.25, 0.20, 0.02, 0.08, box]
  Sponge-CleaningImplement: [0.11, 0.07, 0.03, 0.01, box]
  Dishcloth: [0.15, 0.15, 0.01, 0.03, box]
  Brush-Cleaning: [0.22, 0.06, 0.05, 0.08, box]
  Broom: [0.30, 0.05, 1.3, 0.6, box]
  Mop: [0.35, 0.10, 1.3, 0.8, box]
  TrashContainer: [0.35, 0.35, 0.6, 3.0, cylinder]
  WasteBasket: [0.28, 0.28, 0.35, 1.0, cylinder]
  DishwashingSoap: [0.07, 0.05, 0.20, 0.5, box]
  Detergent: [0.10, 0.07, 0.25, 1.0, box]
  DetergentTab: [0.04, 0.03, 0.015, 0.02, box]
  Candle: [0.03, 0.03, 0.20, 0.08, cylinder]
  Vase: [0.12, 0.12, 0.25, 0.7, cylinder]
  # packaging
  Box-Container: [0.30, 0.20, 0.20, 0.4, box]
  CardboardBox: [0.30, 0.20, 0.20, 0.3, box]
  CardboardBox-Eggs: [0.30, 0.10, 0.07, 0.1, box]
  WaxedCardboardCarton: [0.07, 0.07, 0.25, 1.05, box]
  Carton: [0.07, 0.07, 0.25, 1.05, box]
  Bag: [0.30, 0.20, 0.35, 0.05, box]
  PlasticBag: [0.30, 0.20, 0.35, 0.01, box]
  Jar: [0.08, 0.08, 0.12, 0.4, cylinder]
  Bottle: [0.08, 0.08, 0.28, 0.5, cylinder]
  Can-Container: [0.075, 0.075, 0.11, 0.45, cylinder]
  Packet: [0.12, 0.08, 0.02, 0.08, box]
  LunchBox: [0.20, 0.15, 0.07, 0.3, box]
  Basket: [0.40, 0.30, 0.25, 0.8, box]
  Bucket: [0.30, 0.30, 0.30, 0.8, cylinder]
  # foods and drinks in the form a robot handles them
  Bread: [0.25, 0.11, 0.11, 0.5, box]
  Bread-Slice: [0.11, 0.10, 0.012, 0.03, box]
  Toast: [0.11, 0.10, 0.012, 0.03, box]
  Bagel: [0.10, 0.10, 0.03, 0.1, cylinder]
  BreadRoll: [0.10, 0.08, 0.06, 0.06, sphere]
  Croissant: [0.14, 0.07, 0.05, 0.06, box]
  Pancake: [0.15, 0.15, 0.01, 0.06, cylinder]
  Waffle: [0.18, 0.18, 0.02, 0.08, box]
  Muffin: [0.07, 0.07, 0.07, 0.1, cylinder]
  Cake: [0.24, 0.24, 0.08, 1.0, cylinder]
  Pie: [0.24, 0.24, 0.05, 0.9, cylinder]
  Cookie: [0.06, 0.06, 0.01, 0.015, cylinder]
  Pizza: [0.30, 0.30, 0.02, 0.6, cylinder]
  Sandwich: [0.12, 0.10, 0.05, 0.2, box]
  Egg-Chickens: [0.045, 0.045, 0.06, 0.06, sphere]
  Egg-Foodstuff: [0.045, 0.045, 0.06, 0.06, sphere]
  Butter: [0.12, 0.065, 0.035, 0.25, box]
  Margarine: [0.12, 0.09, 0.06, 0.25, box]
  Cheese: [0.10, 0.07, 0.05, 0.2, box]
  Yogurt: [0.07, 0.07, 0.08, 0.15, cylinder]
  Jam: [0.07, 0.07, 0.10, 0.35, cylinder]
  Honey: [0.07, 0.07, 0.12, 0.5, cylinder]
  PeanutButter: [0.08, 0.08, 0.11, 0.45, cylinder]
  Milk: [0.07, 0.07, 0.25, 1.03, box]
  Juice: [0.07, 0.07, 0.25, 1.05, box]
  Water: [0.07, 0.07, 0.25, 1.0, cylinder]
  SoftDrink: [0.066, 0.066, 0.122, 0.37, cylinder]
  Beer: [0.066, 0.066, 0.24, 0.55, cylinder]
  Wine: [0.075, 0.075, 0.30, 1.2, cylinder]
  BreakfastCereal: [0.19, 0.07, 0.28, 0.5, box]
  Pasta: [0.25, 0.08, 0.04, 0.5, box]
  Rice: [0.18, 0.08, 0.05, 1.0, box]
  PancakeMix: [0.09, 0.09, 0.25, 0.4, cylinder]
  MixForBakedGoods: [0.15, 0.06, 0.22, 0.5, box]
  WheatFlour: [0.16, 0.08, 0.22, 1.0, box]
  Flour: [0.16, 0.08, 0.22, 1.0, box]
  Sugar: [0.12, 0.08, 0.18, 1.0, box]
  TableSalt: [0.04, 0.04, 0.09, 0.1, cylinder]
  Pepper-TheSpice: [0.04, 0.04, 0.09, 0.08, cylinder]
  Spice: [0.04, 0.04, 0.09, 0.05, cylinder]
  VegetableOil: [0.07, 0.07, 0.28, 0.9, cylinder]
  Vinegar: [0.06, 0.06, 0.25, 0.6, cylinder]
  Sauce: [0.06, 0.06, 0.18, 0.4, cylinder]
  Syrup: [0.07, 0.07, 0.20, 0.5, cylinder]
  TeaBag: [0.06, 0.05, 0.005, 0.002, box]
  CoffeeBeans: [0.10, 0.07, 0.18, 0.5, box]
  EdibleFruit: [0.08, 0.08, 0.08, 0.18, sphere]
  Banana: [0.19, 0.04, 0.04, 0.12, box]
  Grape: [0.02, 0.02, 0.02, 0.005, sphere]
  Strawberry: [0.03, 0.03, 0.04, 0.015, sphere]
  Berry: [0.015, 0.015, 0.015, 0.003, sphere]
  Melon: [0.18, 0.18, 0.20, 1.5, sphere]
  Vegetable-Food: [0.08, 0.08, 0.08, 0.15, sphere]
  Carrot: [0.18, 0.03, 0.03, 0.07, cylinder]
  Cucumber: [0.22, 0.05, 0.05, 0.3, cylinder]
  Lettuce: [0.18, 0.18, 0.15, 0.5, sphere]
  Sausage: [0.13, 0.025, 0.025, 0.06, cylinder]
  Meat: [0.15, 0.10, 0.03, 0.3, box]
  Fish: [0.25, 0.08, 0.04, 0.4, box]
  Candy: [0.05, 0.02, 0.01, 0.01, box]
  CandyBar: [0.12, 0.03, 0.02, 0.05, box]
  Cracker-FoodItem: [0.06, 0.06, 0.005, 0.005, box]
  IceCream: [0.15, 0.10, 0.10, 0.5, box]
  # the rest of the home
  Blanket: [0.40, 0.30, 0.10, 1.5, box]
  Pillow: [0.60, 0.40, 0.12, 0.6, box]
  Computer: [0.33, 0.23, 0.02, 1.5, box]
  RemoteControl: [0.18, 0.05, 0.02, 0.1, box]
  BookCopy: [0.23, 0.15, 0.03, 0.5, box]
  Newspaper: [0.30, 0.25, 0.01, 0.2, box]
  CellularTelephone: [0.15, 0.07, 0.008, 0.18, box]
  Lightbulb: [0.06, 0.06, 0.11, 0.03, sphere]
  HairDryer: [0.25, 0.09, 0.22, 0.6, box]
  Toilet: [0.70, 0.40, 0.75, 30.0, box]
